<?xml version="1.0" encoding="UTF-8"?>
<!--
  foilcat yacht configuration: the catamaran of Horel (2019), Table 2, with
  what the paper leaves out taken from AC45 sources or estimated.

  Every value carries its unit; every element is required and unknown
  elements are errors. Sources refer to shared/spec/data.md: "Table 1/2" are
  the paper's tables; "estimate" says how a value was reached.

  Positions are in the yacht frame: x from the transom forward, y from the
  centreplane to port, z from the calm waterline at rest up (m). Angles may
  be given in rad or deg, angular rates in rad/s or deg/s.
-->
<yacht>
  <environment>
    <waterDensity unit="kg/m3">1025</waterDensity>   <!-- data.md Environment: sea water -->
    <airDensity unit="kg/m3">1.225</airDensity>      <!-- data.md Environment -->
    <gravity unit="m/s2">9.81</gravity>              <!-- data.md Environment -->
    <waterDepth unit="m">0</waterDepth>              <!-- 0: infinitely deep water (the paper's open sea) -->
  </environment>

  <!-- The hull: two closed demihulls written by tools/hullgen.c, which chooses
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
    <z unit="m">0.35</z>                             <!-- estimate (data.md): hull, beams and trampoline -->
    <Ixx unit="kg.m2">39.7e3</Ixx>                   <!-- Table 2: IGx -->
    <Iyy unit="kg.m2">27.7e3</Iyy>                   <!-- Table 2: IGy -->
    <Izz unit="kg.m2">66.9e3</Izz>                   <!-- Table 2: IGz -->
    <Ixz unit="kg.m2">0</Ixz>                        <!-- estimate: not given; a symmetric platform has a small one -->
  </hull>
  <wing>
    <mass unit="kg">445</mass>                       <!-- Table 2: wing mass -->
    <x unit="m">8.0</x>                              <!-- estimate (data.md): mast step -->
    <y unit="m">0</y>
    <z unit="m">8.0</z>                              <!-- estimate (data.md): wing CoG height -->
    <!-- estimate: a slender 21.5 m wing (AC45, data.md) as a uniform rod,
         m h^2 / 12 = 445 x 21.5^2 / 12 = 17.1e3 kg m2 about x and y; about
         its own axis m c^2 / 12 with a 3 m mean chord -->
    <Ixx unit="kg.m2">17.1e3</Ixx>
    <Iyy unit="kg.m2">17.1e3</Iyy>
    <Izz unit="kg.m2">334</Izz>
    <Ixz unit="kg.m2">0</Ixz>
  </wing>
  <crew>
    <mass unit="kg">525</mass>                       <!-- Table 2: crew mass -->
    <x unit="m">5.5</x>                              <!-- estimate (data.md): crew position -->
    <y unit="m">0</y>
    <z unit="m">0.9</z>
    <!-- estimate: the crew as a point mass at G_crew (H 11) -->
    <Ixx unit="kg.m2">0</Ixx>
    <Iyy unit="kg.m2">0</Iyy>
    <Izz unit="kg.m2">0</Izz>
    <Ixz unit="kg.m2">0</Ixz>
  </crew>

  <!-- [ext] constant added mass, off as in the paper. Values from the
       added-mass ratios of data.md (Fossen's Otter twin hull) applied to the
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

  <!-- (H 18) B1 = 2 zeta sqrt(C M) from the damping ratios of data.md
       (catamaran defaults); quadratic terms zero until decay data exist
       (model.md 3.3). -->
  <damping>
    <heaveRatio unit="1">0.3</heaveRatio>
    <rollRatio unit="1">0.2</rollRatio>
    <pitchRatio unit="1">0.4</pitchRatio>
    <heaveQuadratic unit="N.s2/m2">0</heaveQuadratic>
    <rollQuadratic unit="N.m.s2/rad2">0</rollQuadratic>
    <pitchQuadratic unit="N.m.s2/rad2">0</pitchQuadratic>
    <wettedWeighting>true</wettedWeighting>         <!-- [ext] model.md 3.3 -->
  </damping>

  <!-- Actuator limits (data.md estimates). timeConstant: estimate, the
       servo's response to small errors (0.05 s, well below the heave period
       of about 0.8 s). -->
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
      <min unit="deg">-25</min>
      <max unit="deg">25</max>
      <rate unit="deg/s">20</rate>
      <timeConstant unit="s">0.05</timeConstant>
    </wing>
  </actuators>

  <!-- Table 1: gains of the controllers (H 30-32) -->
  <controllers>
    <heading>
      <gain unit="rad/rad">4</gain>
      <derivativeTime unit="s">0.005</derivativeTime>
    </heading>
    <rideHeight>
      <gain unit="rad/m">2</gain>
      <derivativeTime unit="s">2.5e-4</derivativeTime>
    </rideHeight>
    <pitch>
      <gain unit="rad/rad">4</gain>
      <derivativeTime unit="s">2.5e-3</derivativeTime>
    </pitch>
  </controllers>

  <propulsion>
    <!-- estimate: prescribed-speed mode returns u to its set point with this
         time constant after a disturbance (1 s, a stiff but smooth hold) -->
    <speedTimeConstant unit="s">1.0</speedTimeConstant>
  </propulsion>
</yacht>
