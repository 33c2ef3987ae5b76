<!--
  Walker2d: the hopper's torso on two legs, for the task Walker2d-v4
  (mujoco/walker2d.cpp). Our own writing of the physical parameters of
  Gymnasium's walker2d.xml, the model Walker2d-v4 loads (docs/mujoco.md,
  "Walker2d"). As in that model, the left foot has friction 1.9 and the
  right 0.9; Gymnasium's -v5 model evens them out, -v4 keeps them.

  Local coordinates, each body's frame at the joint that moves it (the
  geometry is the published one; only where the frames sit differs).

  State: qpos = (rootx, rootz, rooty, thigh, leg, foot, thigh_left,
  leg_left, foot_left), qvel alike; rootz is the torso's height (ref 1.25).
-->
<mujoco model="walker2d">
  <!-- Masses from the capsules at 1000 kg/m^3: 23.68 kg in all. -->
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="0.002" integrator="RK4"/>

  <default>
    <joint type="hinge" axis="0 -1 0" limited="true" armature="0.01" damping="0.1"/>
    <!-- The walker's geoms touch the floor (contype 1 meets its
         conaffinity 1) but never each other (conaffinity 0). -->
    <geom type="capsule" contype="1" conaffinity="0" condim="3" density="1000" friction="0.9 0.1 0.1"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="100"/>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="40 40 40" conaffinity="1" friction="0.7 0.1 0.1"/>

    <body name="torso" pos="0 0 1.25">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false" armature="0" damping="0"/>
      <joint name="rootz" type="slide" axis="0 0 1" ref="1.25" limited="false" armature="0" damping="0"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false" armature="0" damping="0"/>
      <geom name="torso_geom" fromto="0 0 0.2  0 0 -0.2" size="0.05"/>

      <!-- Right leg. -->
      <body name="thigh" pos="0 0 -0.2">
        <joint name="thigh_joint" range="-150 0"/>
        <geom name="thigh_geom" fromto="0 0 0  0 0 -0.45" size="0.05"/>
        <body name="leg" pos="0 0 -0.45">
          <joint name="leg_joint" range="-150 0"/>
          <geom name="leg_geom" fromto="0 0 0  0 0 -0.5" size="0.04"/>
          <!-- A 0.2 m foot pointing forward from the ankle. -->
          <body name="foot" pos="0 0 -0.5">
            <joint name="foot_joint" range="-45 45"/>
            <geom name="foot_geom" fromto="0 0 0  0.2 0 0" size="0.06"/>
          </body>
        </body>
      </body>

      <!-- Left leg: the same bodies, hinged at the same hip. -->
      <body name="thigh_left" pos="0 0 -0.2">
        <joint name="thigh_left_joint" range="-150 0"/>
        <geom name="thigh_left_geom" fromto="0 0 0  0 0 -0.45" size="0.05"/>
        <body name="leg_left" pos="0 0 -0.45">
          <joint name="leg_left_joint" range="-150 0"/>
          <geom name="leg_left_geom" fromto="0 0 0  0 0 -0.5" size="0.04"/>
          <body name="foot_left" pos="0 0 -0.5">
            <joint name="foot_left_joint" range="-45 45"/>
            <geom name="foot_left_geom" fromto="0 0 0  0.2 0 0" size="0.06" friction="1.9 0.1 0.1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- +-100 N m per hinge: right thigh, leg, foot, then the left ones. -->
  <actuator>
    <motor name="thigh" joint="thigh_joint"/>
    <motor name="leg" joint="leg_joint"/>
    <motor name="foot" joint="foot_joint"/>
    <motor name="thigh_left" joint="thigh_left_joint"/>
    <motor name="leg_left" joint="leg_left_joint"/>
    <motor name="foot_left" joint="foot_left_joint"/>
  </actuator>
</mujoco>
