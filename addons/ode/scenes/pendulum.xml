<?xml version="1.0" encoding="UTF-8"?>
<!-- The DC-motor driven inverted pendulum of dynamics/pendulum + task/pendulum/swingup, built from
     rigid bodies: one pole hinged to the world, driven by a DC motor with a voltage input.
     Observation [phi, omega] with phi = pi upright (phi = 0 hanging down), action = voltage in
     [-3, 3] V (the motor clips it), reward -5 a^2 - 0.1 omega^2 - u^2 with a the distance from
     upright and u the unclipped action; 100 steps of 0.03 s per episode.
     The hinge is created with the pole hanging down, so its zero angle is "down" and
     theta (0 = upright, as dynamics/pendulum) = hinge angle + pi. -->
<configuration>
  <version>1.1</version>
  <constants>
    <pi>2*acos(0)</pi>
    <!-- ODE steps per control step; a file that includes this one can define its own -->
    <substeps>120</substeps>
    <!-- dynamics/pendulum constants (environment facts, section 1) -->
    <J>0.000191</J>          <!-- inertia about the axis, kg m^2 -->
    <m>0.055</m>             <!-- mass, kg -->
    <g>9.81</g>
    <l>0.042</l>             <!-- distance of the centre of mass from the axis, m -->
    <b>0.000003</b>          <!-- viscous damping, N m s/rad -->
    <K>0.0536</K>            <!-- motor constant, N m/A -->
    <R>9.5</R>               <!-- armature resistance, Ohm -->
    <maxvoltage>3</maxvoltage>
    <!-- The DC motor model gives tau = k (V - k w)/R'. With k = K + b R/K and R' = k R/K it
         equals (K/R) V - (K^2/R + b) w: the motor and the viscous damping of the pendulum. -->
    <motork>K + b*R/K</motork>
    <motorR>motork*R/K</motorR>
    <dt>0.03</dt>
  </constants>

  <ode>
    <steptime>dt</steptime>
    <subsamplingfactor>substeps</subsamplingfactor>
    <gravityZ>-g</gravityZ>
    <anchor>
      <name>pivot</name>
      <x>0</x><y>0</y><z>0</z>
    </anchor>
    <object>
      <name>robot</name>
      <body>
        <name>pole</name>
        <mass>m</mass>
        <!-- inertia about the centre of mass: J minus the point-mass part m l^2 -->
        <IXX>J - m*l*l</IXX>
        <IYY>J - m*l*l</IYY>
        <IZZ>J - m*l*l</IZZ>
        <anchor>
          <name>axis</name>
          <x>0</x><y>0</y><z>l</z>
        </anchor>
      </body>
      <initialcondition>
        <bodyname>pole</bodyname>
        <rotation>
          <axis><x>0</x><y>1</y><z>0</z></axis>
          <angle>0</angle>
        </rotation>
      </initialcondition>
      <joint>
        <name>hinge</name>
        <type>hinge</type>
        <anchor1><bodyname>pole</bodyname><anchorname>axis</anchorname></anchor1>
        <anchor2><bodyname>world</bodyname><anchorname>pivot</anchorname></anchor2>
        <axisX>0</axisX><axisY>1</axisY><axisZ>0</axisZ>
        <motor>
          <type>servo</type>
          <torqueconstant>motork</torqueconstant>
          <terminalresistance>motorR</terminalresistance>
          <gearboxratio>1</gearboxratio>
          <gearboxefficiency>1</gearboxefficiency>
          <supplyvoltage>maxvoltage</supplyvoltage>
        </motor>
      </joint>
    </object>
  </ode>

  <policy>
    <trialTimeoutSeconds>2.99</trialTimeoutSeconds>
    <statevar>
      <expression>robot.hinge.angle &lt; 0 ? robot.hinge.angle + 2*pi : robot.hinge.angle</expression>
      <min>0</min>
      <max>2*pi</max>
    </statevar>
    <statevar>
      <expression>robot.hinge.anglerate</expression>
      <min>-12*pi</min>
      <max>12*pi</max>
    </statevar>
    <actionvar>
      <variable>robot.hinge.voltage</variable>
      <expression>x</expression>
      <min>-maxvoltage</min>
      <max>maxvoltage</max>
    </actionvar>
    <reward>
      <expression>-5*(robot.hinge.angle > 0 ? robot.hinge.angle - pi : robot.hinge.angle + pi)^2 - 0.1*robot.hinge.anglerate^2 - robot.hinge.voltage^2</expression>
      <min>-5*pi*pi - 0.1*(12*pi)^2 - maxvoltage^2</min>
      <max>0</max>
    </reward>
  </policy>
</configuration>
