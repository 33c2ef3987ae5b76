<!--
  Hopper: a planar one-legged robot (torso, thigh, leg, foot) for the task
  Hopper-v4 (mujoco/hopper.cpp). Our own writing of the physical parameters
  of Gymnasium's hopper.xml, the model Hopper-v4 loads (docs/mujoco.md,
  "Hopper"): the same capsules, joints, limits, armature, damping, gears,
  contact settings and integrator.

  Written in local coordinates with each body's frame at the joint that
  moves it, so that every joint sits at its body's origin. Gymnasium's file
  puts the frames elsewhere; the geometry, and so the dynamics, are the same.

  State: qpos = (rootx, rootz, rooty, thigh, leg, foot), qvel alike; rootz
  is the torso's height itself (ref = 1.25), rooty its pitch.
-->
<mujoco model="hopper">
  <!-- Masses and inertias from the capsules at the default density,
       1000 kg/m^3: 15.82 kg in all. -->
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="0.002" integrator="RK4"/>

  <default>
    <!-- Every hinge of the leg: limited, with armature and damping 1. -->
    <joint type="hinge" axis="0 -1 0" limited="true" armature="1" damping="1"/>
    <!-- Every geom, the floor too: soft contacts, 1 mm margin; all collide
         with all (contype = conaffinity = 1). -->
    <geom type="capsule" contype="1" conaffinity="1" condim="1" margin="0.001"
          solref="0.02 1" solimp="0.8 0.8 0.01" friction="0.9 0.005 0.0001"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="200"/>
  </default>

  <worldbody>
    <!-- condim 3 here makes every contact with the floor a frictional one
         (a contact takes the larger condim of its two geoms). -->
    <geom name="floor" type="plane" size="20 20 0.125" condim="3" friction="1 0.005 0.0001"/>

    <body name="torso" pos="0 0 1.25">
      <!-- The planar root: slide in x and z, pitch about y; free of limits,
           armature and damping. -->
      <joint name="rootx" type="slide" axis="1 0 0" limited="false" armature="0" damping="0"/>
      <joint name="rootz" type="slide" axis="0 0 1" ref="1.25" limited="false" armature="0" damping="0"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false" armature="0" damping="0"/>
      <!-- 0.4 m long between the hip (z = 1.05) and the top (z = 1.45). -->
      <geom name="torso_geom" fromto="0 0 0.2  0 0 -0.2" size="0.05"/>

      <body name="thigh" pos="0 0 -0.2">
        <joint name="thigh_joint" range="-150 0"/>
        <geom name="thigh_geom" fromto="0 0 0  0 0 -0.45" size="0.05"/>

        <body name="leg" pos="0 0 -0.45">
          <joint name="leg_joint" range="-150 0"/>
          <geom name="leg_geom" fromto="0 0 0  0 0 -0.5" size="0.04"/>

          <!-- The ankle is 0.1 m above the ground; the foot reaches 0.13 m
               back and 0.26 m forward of it, with twice the friction. -->
          <body name="foot" pos="0 0 -0.5">
            <joint name="foot_joint" range="-45 45"/>
            <geom name="foot_geom" fromto="-0.13 0 0  0.26 0 0" size="0.06" friction="2 0.005 0.0001"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- One torque motor per hinge, +-200 N m at full control. -->
  <actuator>
    <motor name="thigh" joint="thigh_joint"/>
    <motor name="leg" joint="leg_joint"/>
    <motor name="foot" joint="foot_joint"/>
  </actuator>
</mujoco>
