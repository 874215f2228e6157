/* Rigid-body dynamics with linear hydrostatics against independent results:
 * free-decay periods of the analytic linear oscillators (heave, roll with the
 * roll-yaw inertia coupling, pitch, a coupled heave-pitch mode, added mass),
 * energy conservation without damping, dissipation with it, the convergence
 * order of RK4 and Euler against the exact heave solution, the solver's
 * re-initialisation economy, prescribed-speed propulsion, and the capsize
 * answer. */
#include "check.h"
#include "fc_internal.h"

#define PI 3.14159265358979323846

/* The default yacht's masses and damping with a linear stiffness of its
 * size, given here: these tests check the rigid body against the analytic
 * linear oscillators of whatever stiffness the model is given (the mesh
 * computes the real one, tested in test_hydrostatics). */
static fc_Config loadConfig(void)
{
    fc_Config cfg;
    char err[1024];
    if (fc_ConfigLoad(FC_TEST_CONFIG, &cfg, err, sizeof err) != FC_OK) {
        fprintf(stderr, "cannot load %s: %s\n", FC_TEST_CONFIG, err);
        exit(2);
    }
    cfg.linear = (fc_LinearHydrostatics){159.2e3, 2.253e6, 2.068e6, 38.6e3, 0.0};
    cfg.wettedSurfaceRest = 27.0;
    return cfg;
}

static fc_ModelDef quietDef(int solver, double step)
{
    fc_ModelDef d = fc_DefaultModelDef();
    d.solver = solver;
    d.maxStep = step;
    d.tolerance = 1e-10;
    d.hydrostatics = FC_HYDROSTATICS_LINEAR;
    d.excluded = 1u << FC_WRENCH_HULL | 1u << FC_WRENCH_RUDDERS | 1u << FC_WRENCH_SAIL; /* the rigid body alone */
    d.propulsionMode = FC_PROPULSION_NONE;
    d.initialSpeed = 0.0;
    return d;
}

static fc_Config undamped(void)
{
    fc_Config cfg = loadConfig();
    for (int i = 0; i < 3; i++) cfg.damping.ratio[i] = 0.0, cfg.damping.quadratic[i] = 0.0;
    return cfg;
}

/* Mean period from upward crossings of the signal's mean, located by linear
 * interpolation between samples. */
static double period(const double *t, const double *x, int n)
{
    double mean = 0.0;
    for (int i = 0; i < n; i++) mean += x[i];
    mean /= n;
    double first = NAN, last = NAN;
    int count = 0;
    for (int i = 1; i < n; i++) {
        double a = x[i - 1] - mean, b = x[i] - mean;
        if (a < 0.0 && b >= 0.0) {
            double tc = t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a);
            if (count == 0) first = tc;
            last = tc;
            count++;
        }
    }
    return count >= 2 ? (last - first) / (count - 1) : NAN;
}

#define NSAMPLE 2001

/* Runs the model for (NSAMPLE - 1) * dt and records state component k. */
static void record(fc_Model *m, int k, double dt, double *t, double *x)
{
    fc_ModelState s;
    for (int i = 0; i < NSAMPLE; i++) {
        if (i > 0 && fc_ModelAdvance(m, i * dt) != FC_OK) {
            fprintf(stderr, "advance failed at %g\n", i * dt);
            exit(2);
        }
        fc_ModelGetState(m, &s);
        t[i] = s.time;
        x[i] = s.y[k];
    }
}

static double t_[NSAMPLE], x_[NSAMPLE];

static void checkPeriod(fc_TestCounts *c, const fc_Config *cfg, fc_ModelDef d, int k, double expected,
                        const char *what)
{
    fc_Inputs in = fc_DefaultInputs();
    char err[1024];
    fc_Model *m = fc_ModelCreate(cfg, NULL, &d, &in, 0.0, err, sizeof err);
    CHECK_TRUE(c, m != NULL, "%s", err);
    if (!m) return;
    record(m, k, 0.01, t_, x_);
    double T = period(t_, x_, NSAMPLE);
    printf("%-28s period %.6f s, analytic %.6f s, error %.2e\n", what, T, expected, fabs(T / expected - 1.0));
    /* RK4 at 2 ms and the interpolated crossings of 20 s at 10 ms give the
     * period to about 1e-7; what the checks tell apart is smaller than 1 %:
     * the roll-yaw coupling Ixz^2 / Iz moves the roll period by 0.2 %, the
     * heave-pitch coupling C35 the coupled mode's by 0.4 % */
    CHECK_NEAR(c, T / expected, 1.0, 1e-5, what);
    fc_ModelDestroy(m);
}

int main(void)
{
    fc_TestCounts c = {0};
    char err[1024];
    const fc_Config base = undamped();
    fc_MassProperties mp = fc_MassCompose(base.component, FC_COMPONENT_COUNT);
    const double m = mp.mass, Ix = mp.inertia[0], Iy = mp.inertia[1], Iz = mp.inertia[2], Ixz = mp.inertia[3];

    /* ---- free decay periods, sqrt(M / C) ---- */
    fc_Config cfg = base;
    cfg.linear.heavePitch = 0.0;
    fc_ModelDef d = quietDef(FC_SOLVER_RK4, 0.002);
    d.initialHeave = 0.05;
    checkPeriod(&c, &cfg, d, 2, 2 * PI * sqrt(m / cfg.linear.heave), "heave");

    d = quietDef(FC_SOLVER_RK4, 0.002);
    d.initialPitch = 0.02;
    checkPeriod(&c, &cfg, d, 4, 2 * PI * sqrt(Iy / cfg.linear.pitch), "pitch");

    /* roll drags yaw along through Ixz (no yaw restoring):
     * (Ix - Ixz^2 / Iz) p_dot = K */
    d = quietDef(FC_SOLVER_RK4, 0.002);
    d.initialRoll = 0.05;
    CHECK_TRUE(&c, fabs(Ixz) > 1000.0, "the default yacht has a product of inertia (%g)", Ixz);
    checkPeriod(&c, &cfg, d, 3, 2 * PI * sqrt((Ix - Ixz * Ixz / Iz) / cfg.linear.roll), "roll (with Ixz)");

    /* added mass enters M: heave period 2 pi sqrt((m + A33) / C33) */
    fc_Config added = cfg;
    added.addedMassEnabled = true;
    d = quietDef(FC_SOLVER_RK4, 0.002);
    d.initialHeave = 0.05;
    checkPeriod(&c, &added, d, 2, 2 * PI * sqrt((m + added.addedMass[2]) / added.linear.heave), "heave, added mass");

    /* coupled heave-pitch: det(C - w^2 M) = 0 with M = diag(m, Iy); started on
     * the eigenvector of the first root it oscillates at that root alone */
    {
        fc_Config cc = base;
        double C33 = cc.linear.heave, C55 = cc.linear.pitch, C35 = cc.linear.heavePitch;
        double a = m * Iy, b = -(C33 * Iy + C55 * m), q = C33 * C55 - C35 * C35;
        double w2 = (-b - sqrt(b * b - 4 * a * q)) / (2 * a); /* lower root */
        double v1 = C35, v2 = w2 * m - C33;                   /* (C - w2 M) v = 0, first row */
        double s = 0.03 / fabs(v1);
        d = quietDef(FC_SOLVER_RK4, 0.002);
        d.initialHeave = s * v1;
        d.initialPitch = s * v2;
        checkPeriod(&c, &cc, d, 2, 2 * PI / sqrt(w2), "coupled heave-pitch mode");
    }

    /* ---- energy: conserved without damping, dissipated with it ---- */
    {
        fc_Inputs in = fc_DefaultInputs();
        d = quietDef(FC_SOLVER_RK4, 0.001);
        fc_Model *mod = fc_ModelCreate(&base, NULL, &d, &in, 0.0, err, sizeof err);
        CHECK_TRUE(&c, mod != NULL, "%s", err);
        fc_ModelState st;
        fc_ModelGetState(mod, &st);
        const double nu0[6] = {2.0, 0.3, 0.05, 0.05, 0.02, 0.1};
        st.y[2] += 0.04;
        st.y[3] = 0.05;
        st.y[4] = -0.01;
        for (int i = 0; i < 6; i++) st.y[6 + i] = nu0[i];
        fc_ModelSetState(mod, &st);
        double E0 = fc_ModelEnergy(mod), worst = 0.0;
        for (int i = 1; i <= 1000; i++) {
            fc_ModelAdvance(mod, i * 0.01);
            worst = fmax(worst, fabs(fc_ModelEnergy(mod) / E0 - 1.0));
        }
        printf("energy drift without damping over 10 s (RK4, h = 1 ms): %.2e of %.1f J\n", worst, E0);
        CHECK_NEAR(&c, worst, 0.0, 1e-8, "relative energy drift");
        fc_ModelDestroy(mod);

        fc_Config damped = loadConfig();
        mod = fc_ModelCreate(&damped, NULL, &d, &in, 0.0, err, sizeof err);
        fc_ModelSetState(mod, &st);
        double prev = fc_ModelEnergy(mod);
        bool decreasing = true;
        for (int i = 1; i <= 500; i++) {
            fc_ModelAdvance(mod, i * 0.01);
            double E = fc_ModelEnergy(mod);
            if (E > prev * (1 + 1e-12)) decreasing = false;
            prev = E;
        }
        CHECK_TRUE(&c, decreasing, "damping never adds energy");
        CHECK_TRUE(&c, prev < 0.9 * E0, "damping dissipates (%g of %g J left)", prev, E0);
        fc_ModelDestroy(mod);
    }

    /* ---- the damped free decay against the analytic damped oscillator:
     * B1 = 2 zeta sqrt(C M) (H 18) with yacht.xml's zeta 0.3 in heave and 0.4
     * in pitch (no quadratic term; linear hydrostatics: S_w / S_w0 = 1), from
     * x0 at rest: x(t) = x0 e^{-zeta wn t} (cos wd t + zeta / sqrt(1 - zeta^2)
     * sin wd t), wn = sqrt(C / M), wd = wn sqrt(1 - zeta^2) ---- */
    {
        fc_Config dc = loadConfig();
        dc.linear.heavePitch = 0.0;
        const int dof[2] = {2, 4};
        const double zeta[2] = {0.3, 0.4}, x0[2] = {0.05, 0.02};
        const double wn[2] = {sqrt(dc.linear.heave / m), sqrt(dc.linear.pitch / Iy)};
        for (int j = 0; j < 2; j++) {
            CHECK_NEAR(&c, dc.damping.ratio[j ? 2 : 0], zeta[j], 0.0, "yacht.xml's damping ratio");
            fc_Inputs in = fc_DefaultInputs();
            d = quietDef(FC_SOLVER_RK4, 0.002);
            if (j) d.initialPitch = x0[j];
            else d.initialHeave = x0[j];
            fc_Model *mod = fc_ModelCreate(&dc, NULL, &d, &in, 0.0, err, sizeof err);
            CHECK_TRUE(&c, mod != NULL, "%s", err);
            if (!mod) continue;
            fc_ModelState st;
            fc_ModelGetState(mod, &st);
            const double rest = st.y[dof[j]] - x0[j], wd = wn[j] * sqrt(1 - zeta[j] * zeta[j]);
            double worst = 0.0;
            for (int i = 1; i <= 300; i++) {
                const double t = 0.01 * i;
                fc_ModelAdvance(mod, t);
                fc_ModelGetState(mod, &st);
                const double x = x0[j] * exp(-zeta[j] * wn[j] * t) *
                                 (cos(wd * t) + zeta[j] / sqrt(1 - zeta[j] * zeta[j]) * sin(wd * t));
                worst = fmax(worst, fabs(st.y[dof[j]] - rest - x) / x0[j]);
            }
            printf("damped %s decay (zeta %.1f) against the analytic oscillator over 3 s: %.2e of the start\n",
                   j ? "pitch" : "heave", zeta[j], worst);
            CHECK_NEAR(&c, worst, 0.0, 1e-6, j ? "damped pitch decay: the analytic damped oscillator"
                                               : "damped heave decay: the analytic damped oscillator");
            fc_ModelDestroy(mod);
        }
    }

    /* ---- convergence order against the exact heave oscillation
     * z(t) = zEq + z0 cos(w t) ---- */
    {
        const double tEnd = 5.0, z0 = 0.05, w = sqrt(cfg.linear.heave / m);
        double errAt[2][2];
        const int solvers[2] = {FC_SOLVER_RK4, FC_SOLVER_EULER};
        const double steps[2] = {0.02, 0.0005};
        for (int s = 0; s < 2; s++)
            for (int j = 0; j < 2; j++) {
                fc_Inputs in = fc_DefaultInputs();
                d = quietDef(solvers[s], steps[s] / (1 << j));
                d.initialHeave = z0;
                fc_Model *mod = fc_ModelCreate(&cfg, NULL, &d, &in, 0.0, err, sizeof err);
                fc_ModelAdvance(mod, tEnd);
                fc_ModelState st;
                fc_ModelGetState(mod, &st);
                /* distance in the phase plane (z, w / omega): blind to where
                 * on the cycle tEnd falls */
                errAt[s][j] = hypot(st.y[2] - mp.cg[2] - z0 * cos(w * tEnd), (st.y[8] + z0 * w * sin(w * tEnd)) / w);
                fc_ModelDestroy(mod);
            }
        double rk4 = errAt[0][0] / errAt[0][1], euler = errAt[1][0] / errAt[1][1];
        printf("error ratio when the step halves: RK4 %.2f (h = 20 ms), Euler %.2f (h = 0.5 ms)\n", rk4, euler);
        CHECK_TRUE(&c, rk4 > 13.0 && rk4 < 19.0, "RK4 fourth order: ratio %g", rk4);
        CHECK_TRUE(&c, euler > 1.8 && euler < 2.2, "Euler first order: ratio %g", euler);
    }

    /* ---- adaptive solvers: history kept while nothing changes ---- */
    {
        const int solvers[3] = {FC_SOLVER_CVODE_BDF, FC_SOLVER_CVODE_ADAMS, FC_SOLVER_ARKODE_ERK};
        for (int s = 0; s < 3; s++) {
            long evals[2];
            double z[2];
            for (int restartEachStep = 0; restartEachStep < 2; restartEachStep++) {
                fc_Inputs in = fc_DefaultInputs();
                d = quietDef(solvers[s], 0.05);
                d.tolerance = 1e-6;
                d.initialHeave = 0.05;
                d.initialRoll = 0.05;
                fc_Model *mod = fc_ModelCreate(&base, NULL, &d, &in, 0.0, err, sizeof err);
                for (int i = 1; i <= 200; i++) {
                    if (restartEachStep) fc_ModelRestartSolver(mod);
                    fc_ModelAdvance(mod, i * 0.05);
                }
                fc_Outputs out;
                fc_ModelOutputs(mod, &out);
                evals[restartEachStep] = out.rhsCount;
                z[restartEachStep] = out.eta[2];
                fc_ModelDestroy(mod);
            }
            printf("solver %d: %ld evaluations kept, %ld re-initialised each step\n", solvers[s], evals[0], evals[1]);
            /* a multistep method loses its whole history at a restart; the
             * one-step ERK only its step-size estimate */
            double factor = solvers[s] == FC_SOLVER_ARKODE_ERK ? 1.2 : 2.0;
            CHECK_TRUE(&c, (double)evals[1] > factor * (double)evals[0],
                       "solver %d re-initialises only when told (%ld vs %ld)", solvers[s], evals[0], evals[1]);
            CHECK_NEAR(&c, z[0], z[1], 1e-4, "both runs integrate the same motion");
        }
    }

    /* ---- prescribed surge speed ---- */
    {
        fc_Config dampedCfg = loadConfig();
        fc_Inputs in = fc_DefaultInputs();
        in.speedTarget = 5.0;
        d = fc_DefaultModelDef();
        d.hydrostatics = FC_HYDROSTATICS_LINEAR;
        d.excluded = 1u << FC_WRENCH_HULL | 1u << FC_WRENCH_RUDDERS | 1u << FC_WRENCH_SAIL;
        d.solver = FC_SOLVER_RK4;
        d.initialSpeed = 3.0;
        d.initialRoll = 0.03;
        fc_Model *mod = fc_ModelCreate(&dampedCfg, NULL, &d, &in, 0.0, err, sizeof err);
        fc_Outputs out;
        /* u_dot = (u_target - u) / tau exactly: u(t) = 5 - 2 e^{-t / 1 s} */
        const double tq[2] = {0.5, 2.0};
        for (int i = 0; i < 2; i++) {
            fc_ModelAdvance(mod, tq[i]);
            fc_ModelOutputs(mod, &out);
            printf("prescribed speed from 3 m/s: u(%.1f s) = %.9f m/s, 5 - 2 e^-t = %.9f\n", tq[i], out.nu[0],
                   5.0 - 2.0 * exp(-tq[i]));
            CHECK_NEAR(&c, out.nu[0], 5.0 - 2.0 * exp(-tq[i]), 1e-6, "u(t) = u_target - (u_target - u0) e^{-t / tau}");
        }
        fc_ModelAdvance(mod, 15.0);
        fc_ModelOutputs(mod, &out);
        CHECK_NEAR(&c, out.nu[0], 5.0, 1e-4, "u reaches the set point (time constant 1 s)");
        fc_ModelDestroy(mod);

        /* without hull resistance (left out here) holding the speed takes no thrust */
        d.initialSpeed = 5.0;
        d.initialRoll = 0.0;
        mod = fc_ModelCreate(&dampedCfg, NULL, &d, &in, 0.0, err, sizeof err);
        fc_ModelAdvance(mod, 5.0);
        fc_ModelOutputs(mod, &out);
        CHECK_NEAR(&c, out.nu[0], 5.0, 1e-12, "u held exactly");
        CHECK_NEAR(&c, out.thrust, 0.0, 1e-6, "no resistance, no thrust");
        CHECK_NEAR(&c, out.eta[0], 25.0, 1e-9, "x = u t");
        fc_ModelDestroy(mod);
    }

    /* ---- a capsize ends the step with FC_DISCARD at the last good time ---- */
    {
        fc_Inputs in = fc_DefaultInputs();
        d = quietDef(FC_SOLVER_RK4, 0.01);
        fc_Model *mod = fc_ModelCreate(&base, NULL, &d, &in, 0.0, err, sizeof err);
        fc_ModelState st;
        fc_ModelGetState(mod, &st);
        st.y[3] = 1.3;
        st.y[9] = 8.0; /* 460 deg/s of roll rate */
        CHECK_TRUE(&c, fc_ModelSetState(mod, &st) == FC_OK, "state accepted");
        CHECK_TRUE(&c, fc_ModelAdvance(mod, 0.5) == FC_DISCARD, "capsize gives FC_DISCARD");
        CHECK_NEAR(&c, fc_ModelTime(mod), 0.0, 0.0, "time stays at the last success");
        st.y[0] = NAN;
        CHECK_TRUE(&c, fc_ModelSetState(mod, &st) == FC_ERROR, "a non-finite state is refused");
        fc_ModelDestroy(mod);
    }
    return fc_TestFinish(&c);
}
