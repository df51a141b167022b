<?xml version="1.0" encoding="UTF-8"?>
<!-- The cart-pole of dynamics/cart_pole + task/cart_pole/swingup, built from rigid bodies: a
     1 kg cart on a frictionless rail (slider along x) carrying a 0.1 kg uniform pole of length
     2 l = 1 m on a hinge (axis y). Action = horizontal force on the cart in [-15, 15] N.
     Observation [x, phi, xdot, omega] with phi = pi upright; reward and termination as
     task/cart_pole/swingup (potential of the next state, -10000 and absorbing when |x| > 2.4);
     200 steps of 0.05 s per episode.
     The hinge is created with the pole hanging down, so theta (0 = upright) = hinge angle + pi.
     Unlike dynamics/cart_pole there is no end stop on the rail: the episode ends when the cart
     passes |x| = 2.4, before an end stop would matter. -->
<configuration>
  <version>1.1</version>
  <constants>
    <pi>2*acos(0)</pi>
    <!-- ODE steps per control step; a file that includes this one can define its own -->
    <substeps>50</substeps>
    <!-- dynamics/cart_pole constants (environment facts, section 2) -->
    <g>9.8</g>
    <cartmass>1.0</cartmass>
    <polemass>0.1</polemass>
    <halflength>0.5</halflength>
    <maxforce>15</maxforce>
    <railend>2.4</railend>
    <!-- uniform rod of length 2 l about its centre: m (2 l)^2 / 12 -->
    <poleinertia>polemass*halflength*halflength/3</poleinertia>
    <!-- wrapped distance of the pole from upright, and the task's potential and failure -->
    <alpha>(robot.hinge.angle > 0 ? robot.hinge.angle - pi : robot.hinge.angle + pi)</alpha>
    <failed>(abs(robot.rail.position) > railend)</failed>
  </constants>

  <ode>
    <steptime>0.05</steptime>
    <subsamplingfactor>substeps</subsamplingfactor>
    <gravityZ>-g</gravityZ>
    <anchor>
      <name>origin</name>
      <x>0</x><y>0</y><z>0</z>
    </anchor>
    <object>
      <name>robot</name>
      <body>
        <name>cart</name>
        <mass>cartmass</mass>
        <IXX>0.01</IXX><IYY>0.01</IYY><IZZ>0.01</IZZ>
        <anchor><name>pivot</name><x>0</x><y>0</y><z>0</z></anchor>
      </body>
      <body>
        <name>pole</name>
        <mass>polemass</mass>
        <IXX>poleinertia</IXX><IYY>poleinertia</IYY><IZZ>0.0001</IZZ>
        <anchor><name>top</name><x>0</x><y>0</y><z>halflength</z></anchor>
      </body>
      <initialcondition>
        <bodyname>cart</bodyname>
        <rotation><axis><x>0</x><y>1</y><z>0</z></axis><angle>0</angle></rotation>
      </initialcondition>
      <initialcondition>
        <bodyname>pole</bodyname>
        <rotation><axis><x>0</x><y>1</y><z>0</z></axis><angle>0</angle></rotation>
      </initialcondition>
      <joint>
        <name>rail</name>
        <type>slider</type>
        <anchor1><bodyname>cart</bodyname><anchorname>pivot</anchorname></anchor1>
        <anchor2><bodyname>world</bodyname><anchorname>origin</anchorname></anchor2>
        <axisX>1</axisX><axisY>0</axisY><axisZ>0</axisZ>
        <motor>
          <type>force</type>
        </motor>
      </joint>
      <joint>
        <name>hinge</name>
        <type>hinge</type>
        <anchor1><bodyname>cart</bodyname><anchorname>pivot</anchorname></anchor1>
        <anchor2><bodyname>pole</bodyname><anchorname>top</anchorname></anchor2>
        <!-- ODE measures the angle of the cart (first body) relative to the pole; about -y this
             is the pole's rotation about +y, which tilts its top towards +x as theta does -->
        <axisX>0</axisX><axisY>-1</axisY><axisZ>0</axisZ>
      </joint>
    </object>
  </ode>

  <policy>
    <trialTimeoutSeconds>9.99</trialTimeoutSeconds>
    <statevar>
      <expression>robot.rail.position</expression>
      <min>-railend</min><max>railend</max>
    </statevar>
    <statevar>
      <expression>robot.hinge.angle &lt; 0 ? robot.hinge.angle + 2*pi : robot.hinge.angle</expression>
      <min>0</min><max>2*pi</max>
    </statevar>
    <statevar>
      <expression>robot.rail.positionrate</expression>
      <min>-10</min><max>10</max>
    </statevar>
    <statevar>
      <expression>robot.hinge.anglerate</expression>
      <min>-5*pi</min><max>5*pi</max>
    </statevar>
    <actionvar>
      <variable>robot.rail.force</variable>
      <expression>x</expression>
      <min>-maxforce</min><max>maxforce</max>
    </actionvar>
    <reward>
      <expression>-2*robot.rail.position^2 - 0.1*robot.rail.positionrate^2 - alpha^2 - 0.1*robot.hinge.anglerate^2 - 10000*failed</expression>
      <min>-10000 - 2*railend^2 - 0.1*10^2 - pi^2 - 0.1*(5*pi)^2</min>
      <max>0</max>
    </reward>
    <termination>
      <expression>failed</expression>
    </termination>
  </policy>
</configuration>
