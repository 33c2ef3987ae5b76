<!--
  HalfCheetah: a planar runner of seven bodies (torso with head, a back and
  a front leg of thigh, shin and foot) for the task HalfCheetah-v4
  (mujoco/halfcheetah.cpp). Our own writing of the physical parameters of
  Gymnasium's half_cheetah.xml, the model HalfCheetah-v4 loads
  (docs/mujoco.md, "HalfCheetah"). Each limb capsule is placed by its centre
  and a tilt about y (pos, axisangle), as published: the tilts do not give
  round end points, so a fromto would move them.

  State: qpos = (rootx, rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin,
  ffoot), qvel alike; rootz is the height above the start (0.7 m).
-->
<mujoco model="halfcheetah">
  <!-- The capsules' volumes set how mass is shared out; the total is scaled
       to 14 kg. -->
  <compiler angle="radian" inertiafromgeom="true" settotalmass="14"/>
  <!-- Euler, the default integrator, at 10 ms. -->
  <option timestep="0.01" gravity="0 0 -9.81"/>

  <default>
    <!-- Every leg hinge is a stiff, limited spring about its zero angle;
         each joint below sets its own stiffness and damping. -->
    <joint type="hinge" axis="0 1 0" limited="true" armature="0.1" damping="0.01" stiffness="8"
           solreflimit="0.02 1" solimplimit="0 0.8 0.03"/>
    <geom type="capsule" contype="1" conaffinity="0" condim="3" friction="0.4 0.1 0.1"
          solref="0.02 1" solimp="0 0.8 0.01"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="40 40 40" conaffinity="1"/>

    <body name="torso" pos="0 0 0.7">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false" armature="0" damping="0" stiffness="0"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false" armature="0" damping="0" stiffness="0"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false" armature="0" damping="0" stiffness="0"/>
      <!-- A 1 m spine and a head tilted up in front of it. -->
      <geom name="torso" fromto="-0.5 0 0  0.5 0 0" size="0.046"/>
      <geom name="head" pos="0.6 0 0.1" axisangle="0 1 0 0.87" size="0.046 0.15"/>

      <!-- Back leg, hinged at the spine's rear end. -->
      <body name="bthigh" pos="-0.5 0 0">
        <joint name="bthigh" range="-0.52 1.05" stiffness="240" damping="6"/>
        <geom name="bthigh" pos="0.1 0 -0.13" axisangle="0 1 0 -3.8" size="0.046 0.145"/>
        <body name="bshin" pos="0.16 0 -0.25">
          <joint name="bshin" range="-0.785 0.785" stiffness="180" damping="4.5"/>
          <geom name="bshin" pos="-0.14 0 -0.07" axisangle="0 1 0 -2.03" size="0.046 0.15"/>
          <body name="bfoot" pos="-0.28 0 -0.14">
            <joint name="bfoot" range="-0.4 0.785" stiffness="120" damping="3"/>
            <geom name="bfoot" pos="0.03 0 -0.097" axisangle="0 1 0 -0.27" size="0.046 0.094"/>
          </body>
        </body>
      </body>

      <!-- Front leg, hinged at the spine's front end. -->
      <body name="fthigh" pos="0.5 0 0">
        <joint name="fthigh" range="-1 0.7" stiffness="180" damping="4.5"/>
        <geom name="fthigh" pos="-0.07 0 -0.12" axisangle="0 1 0 0.52" size="0.046 0.133"/>
        <body name="fshin" pos="-0.14 0 -0.24">
          <joint name="fshin" range="-1.2 0.87" stiffness="120" damping="3"/>
          <geom name="fshin" pos="0.065 0 -0.09" axisangle="0 1 0 -0.6" size="0.046 0.106"/>
          <body name="ffoot" pos="0.13 0 -0.18">
            <joint name="ffoot" range="-0.5 0.5" stiffness="60" damping="1.5"/>
            <geom name="ffoot" pos="0.045 0 -0.07" axisangle="0 1 0 -0.6" size="0.046 0.07"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Gears from the hip down: 120, 90, 60 N m behind, 120, 60, 30 in front. -->
  <actuator>
    <motor name="bthigh" joint="bthigh" gear="120"/>
    <motor name="bshin" joint="bshin" gear="90"/>
    <motor name="bfoot" joint="bfoot" gear="60"/>
    <motor name="fthigh" joint="fthigh" gear="120"/>
    <motor name="fshin" joint="fshin" gear="60"/>
    <motor name="ffoot" joint="ffoot" gear="30"/>
  </actuator>
</mujoco>
