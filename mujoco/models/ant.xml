<!--
  Ant: a spherical torso with four two-link legs, free in 3-D, for the task
  Ant-v4 (mujoco/ant.cpp). Our own writing of the physical parameters of
  Gymnasium's ant.xml, the model Ant-v4 loads (docs/mujoco.md, "Ant").

  Each leg leaves the torso along a diagonal of the xy plane: a fixed upper
  segment, a hip turning the rest about z (+-30 degrees), and an ankle
  bending the lower segment about the horizontal axis across the leg
  (between 30 and 70 degrees, towards the ground). The legs are listed
  front left, front right, back (left), right back, so that
  qpos = (x, y, z, quaternion w x y z, hip_1, ankle_1, ..., hip_4, ankle_4).
  The actuators keep Gymnasium's order, which starts with leg 4.
-->
<mujoco model="ant">
  <!-- Light: 5 kg/m^3 gives 0.911 kg in all. -->
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="0.01" integrator="RK4"/>

  <default>
    <joint type="hinge" limited="true" armature="1" damping="1"/>
    <!-- The ant's geoms touch the floor but not each other; 1 cm margin. -->
    <geom type="capsule" contype="1" conaffinity="0" condim="3" density="5" friction="1 0.5 0.5" margin="0.01" size="0.08"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="150"/>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="40 40 40" conaffinity="1"/>

    <!-- Starts 0.75 m up; the body frame is the free joint's, so the
         torso's x position is qpos[0]. -->
    <body name="torso" pos="0 0 0.75">
      <!-- The margin is the published one; a free joint has no limit for it to act on. -->
      <joint name="root" type="free" limited="false" armature="0" damping="0" margin="0.01"/>
      <geom name="torso_geom" type="sphere" size="0.25"/>

      <!-- Leg 1, towards +x +y. -->
      <body name="front_left_leg">
        <geom name="aux_1_geom" fromto="0 0 0  0.2 0.2 0"/>
        <body name="aux_1" pos="0.2 0.2 0">
          <joint name="hip_1" axis="0 0 1" range="-30 30"/>
          <geom name="left_leg_geom" fromto="0 0 0  0.2 0.2 0"/>
          <body pos="0.2 0.2 0">
            <joint name="ankle_1" axis="-1 1 0" range="30 70"/>
            <geom name="left_ankle_geom" fromto="0 0 0  0.4 0.4 0"/>
          </body>
        </body>
      </body>

      <!-- Leg 2, towards -x +y. -->
      <body name="front_right_leg">
        <geom name="aux_2_geom" fromto="0 0 0  -0.2 0.2 0"/>
        <body name="aux_2" pos="-0.2 0.2 0">
          <joint name="hip_2" axis="0 0 1" range="-30 30"/>
          <geom name="right_leg_geom" fromto="0 0 0  -0.2 0.2 0"/>
          <body pos="-0.2 0.2 0">
            <joint name="ankle_2" axis="1 1 0" range="-70 -30"/>
            <geom name="right_ankle_geom" fromto="0 0 0  -0.4 0.4 0"/>
          </body>
        </body>
      </body>

      <!-- Leg 3, towards -x -y. -->
      <body name="back_leg">
        <geom name="aux_3_geom" fromto="0 0 0  -0.2 -0.2 0"/>
        <body name="aux_3" pos="-0.2 -0.2 0">
          <joint name="hip_3" axis="0 0 1" range="-30 30"/>
          <geom name="back_leg_geom" fromto="0 0 0  -0.2 -0.2 0"/>
          <body pos="-0.2 -0.2 0">
            <joint name="ankle_3" axis="-1 1 0" range="-70 -30"/>
            <geom name="third_ankle_geom" fromto="0 0 0  -0.4 -0.4 0"/>
          </body>
        </body>
      </body>

      <!-- Leg 4, towards +x -y. -->
      <body name="right_back_leg">
        <geom name="aux_4_geom" fromto="0 0 0  0.2 -0.2 0"/>
        <body name="aux_4" pos="0.2 -0.2 0">
          <joint name="hip_4" axis="0 0 1" range="-30 30"/>
          <geom name="rightback_leg_geom" fromto="0 0 0  0.2 -0.2 0"/>
          <body pos="0.2 -0.2 0">
            <joint name="ankle_4" axis="1 1 0" range="30 70"/>
            <geom name="fourth_ankle_geom" fromto="0 0 0  0.4 -0.4 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="hip_4" joint="hip_4"/>
    <motor name="ankle_4" joint="ankle_4"/>
    <motor name="hip_1" joint="hip_1"/>
    <motor name="ankle_1" joint="ankle_1"/>
    <motor name="hip_2" joint="hip_2"/>
    <motor name="ankle_2" joint="ankle_2"/>
    <motor name="hip_3" joint="hip_3"/>
    <motor name="ankle_3" joint="ankle_3"/>
  </actuator>
</mujoco>
