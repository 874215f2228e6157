<?xml version="1.0" encoding="UTF-8"?>
<yacht>
  <environment>
    <waterDensity unit="kg/m3">1025</waterDensity>   
    <airDensity unit="kg/m3">1.225</airDensity>      
    <gravity unit="m/s2">9.81</gravity>              
    <waterDepth unit="m">0</waterDepth>              
  </environment>
  <mesh>
    <file>hull.stl</file>
  </mesh>
  <dimensions>
    <length unit="m">13.45</length>                  
    <width unit="m">8.47</width>                     
    <draft unit="m">0.22</draft>                     
  </dimensions>
  <hull>
    <mass unit="kg">1400</mass>                      
    <x unit="m">6.47</x>                             
    <y unit="m">0</y>                                
    <z unit="m">0.35</z>                             
    <Ixx unit="kg.m2">39.7e3</Ixx>                   
    <Iyy unit="kg.m2">27.7e3</Iyy>                   
    <Izz unit="kg.m2">66.9e3</Izz>                   
    <Ixz unit="kg.m2">0</Ixz>                        
  </hull>
  <wing>
    <mass unit="kg">445</mass>                       
    <x unit="m">8.0</x>                              
    <y unit="m">0</y>
    <z unit="m">8.0</z>                              
    <Ixx unit="kg.m2">17.1e3</Ixx>
    <Iyy unit="kg.m2">17.1e3</Iyy>
    <Izz unit="kg.m2">334</Izz>
    <Ixz unit="kg.m2">0</Ixz>
  </wing>
  <crew>
    <mass unit="kg">525</mass>                       
    <x unit="m">5.5</x>                              
    <y unit="m">0</y>
    <z unit="m">0.9</z>
    <Ixx unit="kg.m2">0</Ixx>
    <Iyy unit="kg.m2">0</Iyy>
    <Izz unit="kg.m2">0</Izz>
    <Ixz unit="kg.m2">0</Ixz>
  </crew>
  <addedMass>
    <enabled>false</enabled>
    <surge unit="kg">118</surge>
    <sway unit="kg">3555</sway>                      
    <heave unit="kg">2370</heave>                    
    <roll unit="kg.m2">15.4e3</roll>                 
    <pitch unit="kg.m2">53.4e3</pitch>               
    <yaw unit="kg.m2">116.9e3</yaw>                  
  </addedMass>
  <damping>
    <heaveRatio unit="1">0.3</heaveRatio>
    <rollRatio unit="1">0.2</rollRatio>
    <pitchRatio unit="1">0.4</pitchRatio>
    <heaveQuadratic unit="N.s2/m2">0</heaveQuadratic>
    <rollQuadratic unit="N.m.s2/rad2">0</rollQuadratic>
    <pitchQuadratic unit="N.m.s2/rad2">0</pitchQuadratic>
    <wettedWeighting>true</wettedWeighting>         
  </damping>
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
    </