/* foilcat: the lifting-surface strip model shared by every appendage
 * (docs/model.md#lifting-surfaces, H 23-29): rudders now, T-foils and the L- and V-foils with
 * the foils. Body frame B (origin G, x forward, y port, z up), SI units. */
#ifndef FC_LIFTINGSURFACE_H
#define FC_LIFTINGSURFACE_H

#include "fc_internal.h"
#include "waves.h"

/* A straight surface of constant chord cut into spanwise strips. Its
 * section turns about `axis` (the span direction, or its opposite) by the
 * actuator angle; `axis` is chosen so that a positive angle raises the angle
 * of attack and the lift then points along axis x (motion direction). */
typedef struct {
    double root[3];   /* quarter chord at the root, B [m] */
    double span[3];   /* unit vector, root to tip */
    double axis[3];   /* unit vector, +span or -span */
    double chord[3];  /* unit vector, trailing to leading edge, at zero angle, normal to span */
    double length;    /* span length [m] */
    double chordLength; /* [m] */
    int strips;
    fc_Section section;
} fc_Surface;

/* 3-D lift slope from the section's by the aspect ratio (data.md): Prandtl's
 * lifting line a0 / (1 + a0 / (pi AR)) for AR >= 4, Helmbold's
 * a0 / (sqrt(1 + (a0 / (pi AR))^2) + a0 / (pi AR)) below [1/rad]. */
double fc_LiftSlope(const fc_Section *s, double aspectRatio);

/* C_L(alpha): a alpha before the stall, the flat plate 2 sin(alpha) cos(alpha)
 * after it, blended smoothly over about +-1.3 deg around the stall angle. A
 * stalled plate's force is the pressure's, normal to it, C_N = 2 sin(alpha):
 * its lift is C_N cos(alpha), its drag C_N sin(alpha) (fc_DragCoefficient). */
double fc_LiftCoefficient(const fc_Section *s, double aspectRatio, double alpha);

/* C_D(alpha) = C_D0 + C_L^2 / (pi e AR) attached; C_D0 + 2 sin^2(alpha) stalled. */
double fc_DragCoefficient(const fc_Section *s, double aspectRatio, double alpha);

/* Free-surface factor on C_L at submergence h of a chord c at speed U (H 27-28):
 * f_inf = (1 + 16 (h/c)^2) / (2 + 16 (h/c)^2) for Fn_h = U / sqrt(g h) above
 * 10 / sqrt(h/c), f_0 = 1 + 1 / (16 (h/c)^2) (at most 2) as Fn_h -> 0, a
 * smoothstep in Fn_h between. 1 deep down. */
double fc_FreeSurfaceFactor(double h, double c, double U, double g);

/* The surface turned as a whole by `angle` [rad] about the unit `axis` (B)
 * through its root: span, turning axis and chord rotate together (a V-foil
 * raked about the body's y axis). */
fc_Surface fc_SurfaceTurned(const fc_Surface *s, const double axis[3], double angle);

/* The wrench of a surface at actuator angle `angle` [rad] (H 23-25, 29):
 * per strip the relative water velocity (wave orbital velocity minus the
 * strip's own) normal to the span, the angle of attack from it and the turned
 * chord, lift normal to it and drag along it, scaled by the wet fraction of
 * the strip and, for the lift, by the free-surface factor; moments about G.
 * `wet` (if not NULL) receives the wet fraction of the whole surface. */
fc_Wrench fc_SurfaceWrench(const fc_Surface *s, double angle, const fc_Kinematics *k, const fc_Waves *waves,
                           const fc_Environment *env, double *wet);

/* The model's surfaces (for tests): which 0 the rudders, 1 the T-foils,
 * 2 the main foils (L: shaft, tip, shaft, tip; V: two surfaces), starboard
 * first. */
typedef struct fc_Model fc_Model;
const fc_Surface *fc_ModelSurfaces(const fc_Model *m, int which, int *count);

#endif
