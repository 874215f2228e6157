<?xml version="1.0" encoding="UTF-8"?>
<!--
  foilcat yacht configuration: the catamaran of Horel (2019), Table 2, with
  what the paper leaves out taken from AC45 sources or estimated.

  Every value carries its unit; every element is required and unknown
  elements are errors. Sources refer to docs/data.md: "Table 1/2" are the
  paper's tables; "estimate" says how a value was reached.

  Positions are in the yacht frame: x from the transom forward, y from the
  centreplane to port, z from the calm waterline at rest up (m). Angles may
  be given in rad or deg, angular rates in rad/s or deg/s.
-->
<yacht>
  <environment>
    <waterDensity unit="kg/m3">1025</waterDensity>   <!-- docs/data.md Environment: sea water -->
    <airDensity unit="kg/m3">1.225</airDensity>      <!-- docs/data.md Environment -->
    <gravity unit="m/s2">9.81</gravity>              <!-- docs/data.md Environment -->
    <waterDepth unit="m">0</waterDepth>              <!-- 0: infinitely deep water (the paper's open sea) -->
    <!-- ITTC 7.5-02-01-03 (2011), Fresh Water and Seawater Properties: sea
         water of salinity 35 g/kg at 15 deg C (the ITTC's standard for
         full-scale predictions); for the resistance's Reynolds number -->
    <waterViscosity unit="m2/s">1.1892e-6</waterViscosity>
  </environment>

  <!-- The hull: two closed demihulls written by tools/hullgen/hullgen.c, which chooses
       their waterline beam so that the 2370 kg yacht floats at T = 0.22 m
       and level. The hydrostatics, the equilibrium, the linear stiffness and
       the wetted surface S_w0 all come from this mesh. A relative path is
       taken from this file's folder. -->
  <mesh>
    <file>hull.stl</file>
  </mesh>

  <dimensions>
    <length unit="m">13.45</length>                  <!-- Table 2: LOA, the reference length L -->
    <width unit="m">8.47</width>                     <!-- Table 2: overall width -->
    <draft unit="m">0.22</draft>                     <!-- Table 2: draft T of the bare hull, the foiling boundary -->
  </dimensions>

  <!-- Mass components: each a mass at its CoG with its inertia about that CoG.
       Total 2370 kg (Table 2). -->
  <hull>
    <mass unit="kg">1400</mass>                      <!-- Table 2: yacht (hull) mass -->
    <x unit="m">6.47</x>                             <!-- Table 2: xCoG from the transom -->
    <y unit="m">0</y>                                <!-- symmetric -->
    <z unit="m">0.35</z>                             <!-- estimate (docs/data.md): hull, beams and trampoline -->
    <Ixx unit="kg.m2">39.7e3</Ixx>                   <!-- Table 2: IGx -->
    <Iyy unit="kg.m2">27.7e3</Iyy>                   <!-- Table 2: IGy -->
    <Izz unit="kg.m2">66.9e3</Izz>                   <!-- Table 2: IGz -->
    <Ixz unit="kg.m2">0</Ixz>                        <!-- estimate: not given; a symmetric platform has a small one -->
  </hull>
  <wing>
    <mass unit="kg">445</mass>                       <!-- Table 2: wing mass -->
    <x unit="m">8.0</x>                              <!-- estimate (docs/data.md): mast step -->
    <y unit="m">0</y>
    <z unit="m">8.0</z>                              <!-- estimate (docs/data.md): wing CoG height -->
    <!-- estimate: a slender 21.5 m wing (AC45, docs/data.md) as a uniform rod,
         m h^2 / 12 = 445 x 21.5^2 / 12 = 17.1e3 kg m2 about x and y; about
         its own axis m c^2 / 12 with a 3 m mean chord -->
    <Ixx unit="kg.m2">17.1e3</Ixx>
    <Iyy unit="kg.m2">17.1e3</Iyy>
    <Izz unit="kg.m2">334</Izz>
    <Ixz unit="kg.m2">0</Ixz>
  </wing>
  <crew>
    <mass unit="kg">525</mass>                       <!-- Table 2: crew mass -->
    <x unit="m">5.5</x>                              <!-- estimate (docs/data.md): crew position -->
    <y unit="m">0</y>
    <z unit="m">0.9</z>
    <!-- estimate: the crew as a point mass at G_crew (H 11) -->
    <Ixx unit="kg.m2">0</Ixx>
    <Iyy unit="kg.m2">0</Iyy>
    <Izz unit="kg.m2">0</Izz>
    <Ixz unit="kg.m2">0</Ixz>
    <!-- estimate: where the crew sits with the FMU parameter crew.side = -1
         (starboard) or 1 (port) instead of y above: on the demihull's
         centreline, half the hull spacing (7.683575 / 2 m) out, as an AC45
         crew works from the hulls (no trapezes); x and z as above. The
         righting moment gained against the centreline: 525 kg x 9.81 m/s2 x
         3.84 m = 19.8 kN m -->
    <hikingY unit="m">3.8417875</hikingY>
  </crew>

  <!-- [ext] constant added mass, off as in the paper. Values from the
       added-mass ratios of docs/data.md (Fossen's Otter twin hull) applied to the
       composite mass 2370 kg and inertia about G (Ixx 77.2e3, Iyy 66.8e3,
       Izz 68.8e3 kg m2); surge: estimate 5 % of the mass. -->
  <addedMass>
    <enabled>false</enabled>
    <surge unit="kg">118</surge>
    <sway unit="kg">3555</sway>                      <!-- 1.5 m -->
    <heave unit="kg">2370</heave>                    <!-- 1.0 m -->
    <roll unit="kg.m2">15.4e3</roll>                 <!-- 0.2 Ix -->
    <pitch unit="kg.m2">53.4e3</pitch>               <!-- 0.8 Iy -->
    <yaw unit="kg.m2">116.9e3</yaw>                  <!-- 1.7 Iz -->
  </addedMass>

  <!-- (H 18) B1 = 2 zeta sqrt(C M) from the damping ratios of docs/data.md
       (catamaran defaults); quadratic terms zero until decay data exist
       (docs/model.md#damping). -->
  <damping>
    <heaveRatio unit="1">0.3</heaveRatio>
    <rollRatio unit="1">0.2</rollRatio>
    <pitchRatio unit="1">0.4</pitchRatio>
    <heaveQuadratic unit="N.s2/m2">0</heaveQuadratic>
    <rollQuadratic unit="N.m.s2/rad2">0</rollQuadratic>
    <pitchQuadratic unit="N.m.s2/rad2">0</pitchQuadratic>
    <wettedWeighting>true</wettedWeighting>         <!-- [ext] docs/model.md#damping -->
  </damping>

  <!-- Actuator limits (docs/data.md estimates). timeConstant: estimate, the
       servo's response to small errors (0.05 s, well below the heave period
       of about 0.8 s). The wing: estimate, +-90 deg instead of docs/data.md's
       +-25 deg: an AC45 wing turns on a ball at the mast foot and must feather
       to the apparent wind to depower; with +-25 deg it keeps at least
       AWA - 25 deg of angle of attack (11 deg at the paper's close reach,
       AWA 36 deg), cannot ease, and the yacht heels and nose-dives in 30 kn. -->
  <actuators>
    <rudder>
      <min unit="deg">-35</min>
      <max unit="deg">35</max>
      <rate unit="deg/s">30</rate>
      <timeConstant unit="s">0.05</timeConstant>
    </rudder>
    <rake>
      <min unit="deg">-5</min>
      <max unit="deg">12</max>
      <rate unit="deg/s">10</rate>
      <timeConstant unit="s">0.05</timeConstant>
    </rake>
    <tfoil>
      <min unit="deg">-5</min>
      <max unit="deg">5</max>
      <rate unit="deg/s">10</rate>
      <timeConstant unit="s">0.05</timeConstant>
    </tfoil>
    <wing>
      <min unit="deg">-90</min>
      <max unit="deg">90</max>
      <rate unit="deg/s">20</rate>
      <timeConstant unit="s">0.05</timeConstant>
    </wing>
  </actuators>

  <!-- Table 1: gains of the controllers (H 30-32); the wing trim
       controller is an estimate (the paper gives none): the wing's angle of
       attack 12 deg, more when slower than the target (2 deg per m/s), less
       when heeled to leeward (1 deg per deg), within 0..20 deg. -->
  <controllers>
    <wing>
      <angleOfAttack unit="deg">12</angleOfAttack>
      <speedGain unit="deg.s/m">2</speedGain>
      <rollGain unit="rad/rad">1</rollGain>
      <minAngleOfAttack unit="deg">0</minAngleOfAttack>
      <maxAngleOfAttack unit="deg">20</maxAngleOfAttack>
    </wing>
    <heading>
      <gain unit="rad/rad">4</gain>
      <derivativeTime unit="s">0.005</derivativeTime>
    </heading>
    <rideHeight>
      <gain unit="rad/m">2</gain>
      <derivativeTime unit="s">2.5e-4</derivativeTime>
      <!-- [ext] estimate: the set point (H 31) sees ramps to autopilot.rideHeight
           at 0.05 m/s, a take-off in about 9 s: with the rake's 10 deg/s a step
           of 0.44 m saturates the rake and leaves the boat porpoising -->
      <setPointRate unit="m/s">0.05</setPointRate>
    </rideHeight>
    <pitch>
      <gain unit="rad/rad">4</gain>
      <derivativeTime unit="s">2.5e-3</derivativeTime>
    </pitch>
  </controllers>

  <!-- Hull hydrodynamics per demihull (H 19-22, docs/model.md#hull-forces). The
       derivatives are the Delft 372 catamaran's (docs/data.md: Duman and Bal, CFD
       static drift at Fr 0.45, Prime-2: X' = X / (1/2 rho U^2 L T),
       N' = N / (1/2 rho U^2 L^2 T), v' = v / U, r' = r L / U; not confirmed) for the
       whole catamaran, shared equally by the two demihulls. Scaling to the
       yacht: the model's T/L is 0.15/3.00, the yacht's 0.22/13.45; slender-
       body theory makes these Prime-2 values go as T/L, so src/hullforces.c
       multiplies them by (0.22/13.45)/(0.15/3.00) = 0.327 and makes them
       dimensional with L = 13.45 m, T = 0.22 m at each demihull's local speed.
       Each demihull's force acts at its reference point with the local
       velocity there and is weighted by its own S_w / S_w0 (H 22). -->
  <hullForces>
    <referenceX unit="m">6.54</referenceX>      <!-- estimate: centre of lateral area near G's x -->
    <referenceZ unit="m">-0.11</referenceZ>     <!-- estimate: half the draft below the waterline -->
    <spacing unit="m">7.683575</spacing>        <!-- tools/hullgen/hullgen.c: 8.47 m less the waterline beam -->
    <Xvv unit="1">-0.1775</Xvv>
    <Yv unit="1">-0.5833</Yv>
    <Yvvv unit="1">-8.1097</Yvvv>
    <Nv unit="1">-0.2647</Nv>
    <Nvvv unit="1">-2.8373</Nvvv>
    <Yr unit="1">-0.0877</Yr>                  <!-- pure yaw [ext] -->
    <Nr unit="1">-0.0143</Nr>                  <!-- pure yaw [ext] -->
    <yawTerms>true</yawTerms>                  <!-- [ext] false gives (H 20-21) as printed -->
    <modelLength unit="m">3.00</modelLength>   <!-- Delft 372 L_WL (docs/data.md) -->
    <modelDraft unit="m">0.15</modelDraft>     <!-- Delft 372 draft (docs/data.md) -->
    <!-- Surge: the calm-water resistance R_T(Fn) of the Delft 372 model (both
         hulls, fresh water; van 't Veer 1998 tank data as tabulated in
         NepTech's CFD report, docs/data.md) as C_T,m = R_T / (1/2 rho S U^2), taken to the
         yacht at equal Fn by the ITTC-1978 method (src/resistance.c):
         C_T,s = C_T,m - (1 + k) (C_F(Re_m) - C_F(Re_s)), ITTC-1957 line,
         on S_w0 of the mesh; the table, not the X_u u + 1/2 X_uu u^2
         polynomial, which errs by -20 % .. +176 % over the hump. Linear
         between points, held beyond the ends. -->
    <resistance>
      <modelWettedSurface unit="m2">1.95</modelWettedSurface>
      <modelWaterDensity unit="kg/m3">1000</modelWaterDensity>
      <!-- estimate: fresh water at 15 deg C, 1.1386e-6 m2/s (ITTC
           7.5-02-01-03, 2011); the tank's temperature is not given with the
           table -->
      <modelViscosity unit="m2/s">1.1386e-6</modelViscosity>
      <!-- estimate, 1 + k = 1.2 (docs/model.md, Resistance): the table
           cannot give it (a Prohaska plot of its lowest points has its
           intercept at 0.89: at Fn 0.18 C_T,m is 8 % below the ITTC-1957
           line, a partly laminar boundary layer on the 3 m model); form
           factors of slender round-bilge catamarans, interference included,
           lie between about 1.1 and 1.5 (Insel and Molland 1992; Molland,
           Wellicome and Couser 1994); 1.2 is a value in the lower half, as
           for the Delft 372's slender demihulls (L/B 12.5) at its hull
           spacing s/L 0.23 -->
      <formFactor unit="1">1.2</formFactor>
      <!-- tools/hullgen/hullgen.c: the waterline runs from the transom (x = 0) to
           the plumb stem (x = LOA), so L_WL = 13.45 m -->
      <waterlineLength unit="m">13.45</waterlineLength>
      <point fn="0.18" unit="N">3.31</point>
      <point fn="0.24" unit="N">6.60</point>
      <point fn="0.30" unit="N">12.77</point>
      <point fn="0.35" unit="N">16.14</point>
      <point fn="0.40" unit="N">26.23</point>
      <point fn="0.45" unit="N">41.75</point>
      <point fn="0.50" unit="N">52.79</point>
      <point fn="0.55" unit="N">59.08</point>
      <point fn="0.60" unit="N">63.50</point>
      <point fn="0.65" unit="N">66.00</point>
      <point fn="0.70" unit="N">70.60</point>
      <point fn="0.75" unit="N">74.71</point>
    </resistance>
  </hullForces>

  <!-- Twin rudders, one under each hull (docs/data.md estimates: x = 0.3 m, span
       1.2 m below the hull, chord 0.22 m, NACA 0012), as strips of the lifting
       surface model (docs/model.md#lifting-surfaces). This is the port rudder; the starboard
       one mirrors it. -->
  <rudder>
    <x unit="m">0.3</x>
    <y unit="m">3.8417875</y>                  <!-- half the demihull spacing -->
    <rootZ unit="m">-0.066</rootZ>             <!-- hullgen: the transom's depth, 0.3 T -->
    <span unit="m">1.2</span>
    <chord unit="m">0.22</chord>
    <strips unit="1">8</strips>
    <section>
      <liftSlope unit="1/deg">0.108</liftSlope> <!-- NACA 0012 measured (docs/data.md) -->
      <stallAngle unit="deg">15</stallAngle>    <!-- NACA 0012 at Re 1e6 (Sheldahl and Klimas) -->
      <cd0 unit="1">0.0065</cd0>                 <!-- NACA 0012 at 0 deg, Re 1e6 -->
      <oswald unit="1">0.9</oswald>              <!-- estimate: a tapered-free rectangular blade -->
    </section>
  </rudder>

  <!-- Main foils, one per hull near G, on the inboard side (docs/data.md
       estimates), and T-foils at the rudder tips (docs/data.md estimates): strips
       of the lifting-surface model. The port foil is given; the starboard
       one mirrors it. Table 2 of the paper gives the L-foil tip (chord 0.2 m,
       span 1.6 m) and the V-foil (chord 0.37 m, span 2.4 m). -->
  <foils>
    <x unit="m">6.5</x>                        <!-- estimate (docs/data.md): near G -->
    <y unit="m">3.449</y>                      <!-- the inboard side: half spacing less half the waterline beam -->
    <rootZ unit="m">-0.1</rootZ>               <!-- estimate: where the shaft leaves the inboard bilge -->
    <!-- estimate: the lifting parts' section angle at zero rake. H 31 is
         proportional only, so the rake that carries the boat comes with a
         ride-height offset of (rake / K_f); 4 deg lets the L-foils fly at
         10 m/s about 4 cm under the set point. -->
    <incidence unit="deg">4</incidence>
    <L>
      <shaftLength unit="m">1.5</shaftLength>  <!-- estimate (docs/data.md): 1.5 m below the hull -->
      <shaftChord unit="m">0.2</shaftChord>    <!-- estimate (docs/data.md) -->
      <tipSpan unit="m">1.6</tipSpan>          <!-- Table 2 -->
      <tipChord unit="m">0.2</tipChord>        <!-- Table 2 -->
    </L>
    <V>
      <span unit="m">2.4</span>                <!-- Table 2 -->
      <chord unit="m">0.37</chord>             <!-- Table 2 -->
      <dihedral unit="deg">45</dihedral>       <!-- estimate (docs/data.md) -->
    </V>
    <tfoil>
      <span unit="m">0.9</span>                <!-- estimate (docs/data.md) -->
      <chord unit="m">0.15</chord>             <!-- estimate (docs/data.md) -->
    </tfoil>
    <strips unit="1">8</strips>
    <section>
      <liftSlope unit="1/deg">0.108</liftSlope> <!-- NACA 0012 measured (docs/data.md), as the paper's symmetric NACA profiles -->
      <stallAngle unit="deg">15</stallAngle>    <!-- NACA 0012 at Re 1e6 -->
      <cd0 unit="1">0.0065</cd0>                 <!-- NACA 0012 at 0 deg, Re 1e6 -->
      <oswald unit="1">0.9</oswald>              <!-- estimate -->
    </section>
  </foils>

  <!-- The wing sail (H 33-38): its force at the centre of effort, from lift
       and drag of its angle of attack. estimate (docs/data.md, not confirmed): AC45 wing of
       85 m2 and 21.5 m, so AR = 21.5^2 / 85 = 5.4; a thin-aerofoil slope, stall
       at 24 deg (C_L peaks at 1.73 at 22 deg; a flapped wing: C_L max 1.8-2.0), C_D0 0.03
       (0.02-0.05); centre of effort at the mast, 10 m above the waterline
       (0.42 of the span above a foot at 1 m). -->
  <sail>
    <x unit="m">8.0</x>
    <y unit="m">0</y>
    <z unit="m">10</z>
    <area unit="m2">85</area>
    <span unit="m">21.5</span>
    <section>
      <liftSlope unit="1/rad">6.2832</liftSlope>
      <stallAngle unit="deg">24</stallAngle>
      <cd0 unit="1">0.03</cd0>
      <oswald unit="1">0.9</oswald>
    </section>
  </sail>

  <propulsion>
    <!-- estimate: prescribed-speed mode returns u to its set point with this
         time constant after a disturbance (1 s, a stiff but smooth hold) -->
    <speedTimeConstant unit="s">1.0</speedTimeConstant>
  </propulsion>
</yacht>
