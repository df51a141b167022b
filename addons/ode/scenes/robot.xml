<?xml version="1.0" encoding="UTF-8"?>
<!-- The default scene of environment/ode: a wheeled double inverted pendulum. A 2 kg, 0.4 m
     square base plate stands on one motorised rubber wheel (radius 0.05 m, torque motor with
     damping 0.08) and two frictionless glass ball casters; two 0.4 m, 0.1 kg poles in series are
     hinged on the base. Every axis is along x, so the robot drives and the poles swing in the
     y-z plane. Observation: [pole1 angle + pi, pole1 rate, pole2 angle + pi, pole2 rate] (pi is
     upright; pole2's angle is relative to pole1); action: wheel torque in [-3, 3] N m. Reward +1
     per step, -100 and the end of the episode when a pole angle reaches 0.45 pi; timeout 20 s.
     The poles start with a tilt drawn uniformly in +-0.025 pi (re-drawn every episode with
     randomize: 1). -->
<configuration>
  <version>1.1</version>
  <constants>
    <pi>2*acos(0)</pi>
    <!-- materials -->
    <rubber>1</rubber>
    <glass>2</glass>
    <lynoleum>3</lynoleum>
    <!-- dimensions, SI -->
    <basesize>0.4</basesize>
    <basethickness>0.02</basethickness>
    <basemass>2</basemass>
    <wheelradius>0.05</wheelradius>
    <wheelmass>0.2</wheelmass>
    <casterradius>0.05</casterradius>
    <casteroffset>0.15</casteroffset>
    <polelength>0.4</polelength>
    <polemass>0.1</polemass>
    <maxtorque>3</maxtorque>
    <maxinitangle>0.025*pi</maxinitangle>
    <maxangle>0.45*pi</maxangle>
    <!-- the base's centre of mass sits this high above the floor -->
    <fallen>(abs(robot.hinge1.angle) >= maxangle || abs(robot.hinge2.angle) >= maxangle)</fallen>
  </constants>

  <ode>
    <steptime>0.05</steptime>
    <subsamplingfactor>10</subsamplingfactor>
    <gravityZ>-9.81</gravityZ>
    <globalK>3.3e6</globalK>
    <globalD>0</globalD>

    <object>
      <name>floor</name>
      <geom>
        <name>ground</name>
        <type>plane</type>
        <material>lynoleum</material>
        <A>0</A><B>0</B><C>1</C><D>0</D>
      </geom>
    </object>

    <object>
      <name>robot</name>
      <body>
        <name>base</name>
        <mass>basemass</mass>
        <!-- a plate: m (b^2 + t^2)/12 about the horizontal axes, m (2 b^2)/12 about z -->
        <IXX>basemass*(basesize^2 + basethickness^2)/12</IXX>
        <IYY>basemass*(basesize^2 + basethickness^2)/12</IYY>
        <IZZ>basemass*2*basesize^2/12</IZZ>
        <anchor><name>axle</name><x>0</x><y>0</y><z>-wheelradius</z></anchor>
        <anchor><name>top</name><x>0</x><y>0</y><z>basethickness/2</z></anchor>
      </body>
      <body>
        <name>wheel</name>
        <mass>wheelmass</mass>
        <!-- a disc on the x axis -->
        <IXX>wheelmass*wheelradius^2/2</IXX>
        <IYY>wheelmass*wheelradius^2/4</IYY>
        <IZZ>wheelmass*wheelradius^2/4</IZZ>
        <anchor><name>centre</name><x>0</x><y>0</y><z>0</z></anchor>
      </body>
      <body>
        <name>pole1</name>
        <mass>polemass</mass>
        <IXX>polemass*polelength^2/12</IXX>
        <IYY>polemass*polelength^2/12</IYY>
        <IZZ>0.00001</IZZ>
        <anchor><name>bottom</name><x>0</x><y>0</y><z>-polelength/2</z></anchor>
        <anchor><name>top</name><x>0</x><y>0</y><z>polelength/2</z></anchor>
      </body>
      <body>
        <name>pole2</name>
        <mass>polemass</mass>
        <IXX>polemass*polelength^2/12</IXX>
        <IYY>polemass*polelength^2/12</IYY>
        <IZZ>0.00001</IZZ>
        <anchor><name>bottom</name><x>0</x><y>0</y><z>-polelength/2</z></anchor>
      </body>

      <geom>
        <name>tyre</name>
        <type>sphere</type>
        <material>rubber</material>
        <radius>wheelradius</radius>
        <bodyname>wheel</bodyname>
        <x>0</x><y>0</y><z>0</z>
      </geom>
      <geom>
        <name>frontcaster</name>
        <type>sphere</type>
        <material>glass</material>
        <radius>casterradius</radius>
        <bodyname>base</bodyname>
        <x>0</x><y>casteroffset</y><z>-wheelradius</z>
      </geom>
      <geom>
        <name>rearcaster</name>
        <type>sphere</type>
        <material>glass</material>
        <radius>casterradius</radius>
        <bodyname>base</bodyname>
        <x>0</x><y>-casteroffset</y><z>-wheelradius</z>
      </geom>

      <joint>
        <name>wheelaxle</name>
        <type>hinge</type>
        <anchor1><bodyname>base</bodyname><anchorname>axle</anchorname></anchor1>
        <anchor2><bodyname>wheel</bodyname><anchorname>centre</anchorname></anchor2>
        <axisX>1</axisX><axisY>0</axisY><axisZ>0</axisZ>
        <motor>
          <type>torque</type>
          <lineardamping>0.08</lineardamping>
        </motor>
      </joint>
      <joint>
        <name>hinge1</name>
        <type>hinge</type>
        <anchor1><bodyname>base</bodyname><anchorname>top</anchorname></anchor1>
        <anchor2><bodyname>pole1</bodyname><anchorname>bottom</anchorname></anchor2>
        <axisX>1</axisX><axisY>0</axisY><axisZ>0</axisZ>
      </joint>
      <joint>
        <name>hinge2</name>
        <type>hinge</type>
        <anchor1><bodyname>pole1</bodyname><anchorname>top</anchorname></anchor1>
        <anchor2><bodyname>pole2</bodyname><anchorname>bottom</anchorname></anchor2>
        <axisX>1</axisX><axisY>0</axisY><axisZ>0</axisZ>
      </joint>

      <initialcondition>
        <bodyname>base</bodyname>
        <rotation><axis><x>1</x><y>0</y><z>0</z></axis><angle>0</angle></rotation>
      </initialcondition>
      <initialcondition>
        <bodyname>wheel</bodyname>
        <rotation><axis><x>1</x><y>0</y><z>0</z></axis><angle>0</angle></rotation>
      </initialcondition>
      <initialcondition>
        <bodyname>pole1</bodyname>
        <rotation><axis><x>1</x><y>0</y><z>0</z></axis>
          <angle>x*2*maxinitangle - maxinitangle</angle></rotation>
      </initialcondition>
      <initialcondition>
        <bodyname>pole2</bodyname>
        <rotation><axis><x>1</x><y>0</y><z>0</z></axis>
          <angle>x*2*maxinitangle - maxinitangle</angle></rotation>
      </initialcondition>

      <!-- the tyre's lowest point on the floor -->
      <fixedpoint>
        <bodyname>wheel</bodyname>
        <bodyX>0</bodyX><bodyY>0</bodyY><bodyZ>-wheelradius</bodyZ>
        <worldX>0</worldX><worldY>0</worldY><worldZ>0</worldZ>
      </fixedpoint>
    </object>

    <collisions>
      <contact>
        <material1>rubber</material1>
        <material2>lynoleum</material2>
        <mu>1000</mu>
        <K>6000</K>
        <D>300</D>
        <approximation>1</approximation>
      </contact>
      <contact>
        <material1>glass</material1>
        <material2>lynoleum</material2>
        <mu>0</mu>
      </contact>
      <collision>
        <object1>floor</object1>
        <object2>robot</object2>
      </collision>
    </collisions>
  </ode>

  <policy>
    <trialTimeoutSeconds>20</trialTimeoutSeconds>
    <statevar>
      <expression>robot.hinge1.angle + pi</expression>
      <min>0</min><max>2*pi</max>
    </statevar>
    <statevar>
      <expression>robot.hinge1.anglerate</expression>
      <min>-10*pi</min><max>10*pi</max>
    </statevar>
    <statevar>
      <expression>robot.hinge2.angle + pi</expression>
      <min>0</min><max>2*pi</max>
    </statevar>
    <statevar>
      <expression>robot.hinge2.anglerate</expression>
      <min>-10*pi</min><max>10*pi</max>
    </statevar>
    <actionvar>
      <variable>robot.wheelaxle.torque</variable>
      <expression>x</expression>
      <min>-maxtorque</min><max>maxtorque</max>
    </actionvar>
    <reward>
      <expression>fallen ? -100 : 1</expression>
      <min>-100</min><max>1</max>
    </reward>
    <termination>
      <expression>fallen</expression>
    </termination>
  </policy>
</configuration>
