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
    <rudder chord="0.3">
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
    </heading>
    <rideHeight>
      <gain unit="rad/m">2</gain>
      <derivativeTime unit="s">2.5e-4</derivativeTime>
      <setPointRate unit="m/s">0.05</setPointRate>
    </rideHeight>
    <pitch>
      <gain unit="rad/rad">4</gain>
      <derivativeTime unit="s">2.5e-3</derivativeTime>
    </pitch>
  </controllers>
  <hullForces>
    <referenceX unit="m">6.54</referenceX>      
    <referenceZ unit="m">-0.11</referenceZ>     
    <spacing unit="m">7.683575</spacing>        
    <Xvv unit="1">-0.1775</Xvv>
    <Yv unit="1">-0.5833</Yv>
    <Yvvv unit="1">-8.1097</Yvvv>
    <Nv unit="1">-0.2647</Nv>
    <Nvvv unit="1">-2.8373</Nvvv>
    <Yr unit="1">-0.0877</Yr>                  
    <Nr unit="1">-0.0143</Nr>                  
    <yawTerms>true</yawTerms>                  
    <modelLength unit="m">3.00</modelLength>   
    <modelDraft unit="m">0.15</modelDraft>     
    <resistance>
      <modelWettedSurface unit="m2">1.95</modelWettedSurface>
      <modelWaterDensity unit="kg/m3">1000</modelWaterDensity>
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
  <rudder>
    <x unit="m">0.3</x>
    <y unit="m">3.8417875</y>                  
    <rootZ unit="m">-0.066</rootZ>             
    <span unit="m">1.2</span>
    <chord unit="m">0.22</chord>
    <strips unit="1">8</strips>
    <section>
      <liftSlope unit="1/deg">0.108</liftSlope> 
      <stallAngle unit="deg">15</stallAngle>    
      <cd0 unit="1">0.0065</cd0>                 
      <oswald unit="1">0.9</oswald>              
    </section>
  </rudder>
  <foils>
    <x unit="m">6.5</x>                        
    <y unit="m">3.449</y>                      
    <rootZ unit="m">-0.1</rootZ>               
    <incidence unit="deg">4</incidence>
    <L>
      <shaftLength unit="m">1.5</shaftLength>  
      <shaftChord unit="m">0.2</shaftChord>    
      <tipSpan unit="m">1.6</tipSpan>          
      <tipChord unit="m">0.2</tipChord>        
    </L>
    <V>
      <span unit="m">2.4</span>                
      <chord unit="m">0.37</chord>             
      <dihedral unit="deg">45</dihedral>       
    </V>
    <tfoil>
      <span unit="m">0.9</span>                
      <chord unit="m">0.15</chord>             
    </tfoil>
    <strips unit="1">8</strips>
    <section>
      <liftSlope unit="1/deg">0.108</liftSlope> 
      <stallAngle unit="deg">15</stallAngle>    
      <cd0 unit="1">0.0065</cd0>                 
      <oswald unit="1">0.9</oswald>              
    </section>
  </foils>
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
    <speedTimeConstant unit="s">1.0</speedTimeConstant>
  </propulsion>
</yacht>
