<!-- Hexapod modelled on the pexod robot (the lab's URDF hexapod_v2, AURORA resources/): its
     dimensions, collision geometry, masses, inertias, hip yaws and limits; timestep and solver
     from the study in models/README.md. Legs are numbered 0..5 clockwise from the front right. -->
<mujoco model="hexapod">
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <option timestep="0.005" integrator="Euler" solver="Newton" iterations="50" tolerance="1e-8"
          collision="predefined" jacobian="sparse"/>
  <size nconmax="64" njmax="384"/>

  <custom>
    <!-- the lab's servo corrects 1/pi of the position error per physics step -->
    <numeric name="servo_step_fraction" data="0.3183098861837907"/>
    <!-- joint targets = these signs times the controller's (alpha, beta, beta), for hip, knee and
         ankle: the lab's convention, the ankle's joint target equal to the knee's (hexapod.h) -->
    <numeric name="leg_joint_signs" data="-1 1 1"/>
  </custom>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
  </visual>

  <default>
    <!-- servo (engine/servo.h, engine/servo_step.h): every physics step the engine commands
         servo_step_fraction * (q_target - q) / dt, clipped to ctrlrange (the 5 rad/s velocity
         limit), and holds it within forcerange (the 4 N·m effort limit) with each joint's
         friction-loss row, aimed at the command every step: frictionloss only makes MuJoCo
         create the row, solimpfriction sets how much of the command a step reaches (99.9 %).
         ruda does not use kv; a program stepping this file with plain mj_step gets 4 N·m of
         dry friction on each joint instead of the servo. No damping, no armature: the lab's
         URDF has none -->
    <joint type="hinge" range="-1.570796 1.570796" damping="0" armature="0" frictionloss="4"
           solimpfriction="0.999 0.999 0.001"/>
    <velocity kv="0.05" ctrlrange="-5 5" forcerange="-4 4"/>
    <default class="hip"><joint axis="0 0 1"/></default>
    <default class="knee"><joint axis="0 1 0"/></default>
    <default class="ankle"><joint axis="0 -1 0"/></default>
    <!-- only robot-floor contacts: robot geoms have conaffinity 0, the floor contype 0 -->
    <geom contype="1" conaffinity="0" friction="1 0.005 0.0001"/>
    <!-- the URDF's collision boxes (coxa, femur, tibia) collide with the floor; the femur's longer
         visual box is drawn only; no self-collision, as the lab's hexapod runs -->
    <default class="visual"><geom contype="0" conaffinity="0" group="1" rgba="0.25 0.3 0.35 0.5"/></default>
    <default class="limb"><geom type="box" rgba="0.25 0.3 0.35 1"/></default>
    <default class="foot"><geom type="sphere" size="0.025" rgba="0.1 0.1 0.1 1"/></default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.82 0.78" rgb2="0.68 0.68 0.64" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="2 2" texuniform="true" reflectance="0.05"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="50 50 0.1" material="grid" contype="0" conaffinity="1"/>
    <body name="torso" pos="0 0 0.15">
      <inertial pos="0 0 0" mass="0.6791" diaginertia="0.001854 0.003218 0.004888"/>
      <joint name="root" type="free" damping="0" armature="0" frictionloss="0" limited="false"/>
      <geom name="torso" type="box" size="0.114 0.0905 0.021" rgba="0.2 0.45 0.75 1"/>
      <body name="coxa_0" pos="0.093 -0.053 0" euler="0 0 -0.7864">
        <inertial pos="0.028 0 0" mass="0.0199" diaginertia="6.158e-06 5.830e-06 5.830e-06"/>
        <joint name="hip_0" class="hip"/>
        <geom name="coxa_0_box" class="limb" type="box" size="0.0305 0.0205 0.0205" pos="0.028 0 0"/>
        <body name="femur_0" pos="0.056 0 0">
          <inertial pos="0.0405 0 0" mass="0.1872" diaginertia="3.154e-05 1.896e-04 1.972e-04"/>
          <joint name="knee_0" class="knee"/>
          <geom name="femur_0_box" class="limb" type="box" size="0.04175 0.0212 0.01425" pos="0.0405 0 0"/>
          <geom class="visual" type="box" size="0.05175 0.0212 0.01425" pos="0.0405 0 0"/>
          <body name="tibia_0" pos="0.081 0 0">
            <inertial pos="0.039 0 -0.03195" mass="0.0911" fullinertia="1.668e-04 1.605e-04 2.741e-05 0 9.703e-06 0"/>
            <joint name="ankle_0" class="ankle"/>
            <geom name="tibia_0_box" class="limb" type="box" size="0.013 0.013 0.079" pos="0.039 0 -0.03195"/>
            <geom name="foot_0" class="foot" pos="0.039 0 -0.11095"/>
          </body>
        </body>
      </body>
      <body name="coxa_1" pos="0 -0.075 0" euler="0 0 -1.5708">
        <inertial pos="0.028 0 0" mass="0.0199" diaginertia="6.158e-06 5.830e-06 5.830e-06"/>
        <joint name="hip_1" class="hip"/>
        <geom name="coxa_1_box" class="limb" type="box" size="0.0305 0.0205 0.0205" pos="0.028 0 0"/>
        <body name="femur_1" pos="0.056 0 0">
          <inertial pos="0.0405 0 0" mass="0.1872" diaginertia="3.154e-05 1.896e-04 1.972e-04"/>
          <joint name="knee_1" class="knee"/>
          <geom name="femur_1_box" class="limb" type="box" size="0.04175 0.0212 0.01425" pos="0.0405 0 0"/>
          <geom class="visual" type="box" size="0.05175 0.0212 0.01425" pos="0.0405 0 0"/>
          <body name="tibia_1" pos="0.081 0 0">
            <inertial pos="0.039 0 -0.03195" mass="0.0911" fullinertia="1.668e-04 1.605e-04 2.741e-05 0 9.703e-06 0"/>
            <joint name="ankle_1" class="ankle"/>
            <geom name="tibia_1_box" class="limb" type="box" size="0.013 0.013 0.079" pos="0.039 0 -0.03195"/>
            <geom name="foot_1" class="foot" pos="0.039 0 -0.11095"/>
          </body>
        </body>
      </body>
      <body name="coxa_2" pos="-0.093 -0.053 0" euler="0 0 -2.3562">
        <inertial pos="0.028 0 0" mass="0.0199" diaginertia="6.158e-06 5.830e-06 5.830e-06"/>
        <joint name="hip_2" class="hip"/>
        <geom name="coxa_2_box" class="limb" type="box" size="0.0305 0.0205 0.0205" pos="0.028 0 0"/>
        <body name="femur_2" pos="0.056 0 0">
          <inertial pos="0.0405 0 0" mass="0.1872" diaginertia="3.154e-05 1.896e-04 1.972e-04"/>
          <joint name="knee_2" class="knee"/>
          <geom name="femur_2_box" class="limb" type="box" size="0.04175 0.0212 0.01425" pos="0.0405 0 0"/>
          <geom class="visual" type="box" size="0.05175 0.0212 0.01425" pos="0.0405 0 0"/>
          <body name="tibia_2" pos="0.081 0 0">
            <inertial pos="0.039 0 -0.03195" mass="0.0911" fullinertia="1.668e-04 1.605e-04 2.741e-05 0 9.703e-06 0"/>
            <joint name="ankle_2" class="ankle"/>
            <geom name="tibia_2_box" class="limb" type="box" size="0.013 0.013 0.079" pos="0.039 0 -0.03195"/>
            <geom name="foot_2" class="foot" pos="0.039 0 -0.11095"/>
          </body>
        </body>
      </body>
      <body name="coxa_3" pos="-0.093 0.053 0" euler="0 0 2.3516">
        <inertial pos="0.028 0 0" mass="0.0199" diaginertia="6.158e-06 5.830e-06 5.830e-06"/>
        <joint name="hip_3" class="hip"/>
        <geom name="coxa_3_box" class="limb" type="box" size="0.0305 0.0205 0.0205" pos="0.028 0 0"/>
        <body name="femur_3" pos="0.056 0 0">
          <inertial pos="0.0405 0 0" mass="0.1872" diaginertia="3.154e-05 1.896e-04 1.972e-04"/>
          <joint name="knee_3" class="knee"/>
          <geom name="femur_3_box" class="limb" type="box" size="0.04175 0.0212 0.01425" pos="0.0405 0 0"/>
          <geom class="visual" type="box" size="0.05175 0.0212 0.01425" pos="0.0405 0 0"/>
          <body name="tibia_3" pos="0.081 0 0">
            <inertial pos="0.039 0 -0.03195" mass="0.0911" fullinertia="1.668e-04 1.605e-04 2.741e-05 0 9.703e-06 0"/>
            <joint name="ankle_3" class="ankle"/>
            <geom name="tibia_3_box" class="limb" type="box" size="0.013 0.013 0.079" pos="0.039 0 -0.03195"/>
            <geom name="foot_3" class="foot" pos="0.039 0 -0.11095"/>
          </body>
        </body>
      </body>
      <body name="coxa_4" pos="0 0.075 0" euler="0 0 1.5708">
        <inertial pos="0.028 0 0" mass="0.0199" diaginertia="6.158e-06 5.830e-06 5.830e-06"/>
        <joint name="hip_4" class="hip"/>
        <geom name="coxa_4_box" class="limb" type="box" size="0.0305 0.0205 0.0205" pos="0.028 0 0"/>
        <body name="femur_4" pos="0.056 0 0">
          <inertial pos="0.0405 0 0" mass="0.1872" diaginertia="3.154e-05 1.896e-04 1.972e-04"/>
          <joint name="knee_4" class="knee"/>
          <geom name="femur_4_box" class="limb" type="box" size="0.04175 0.0212 0.01425" pos="0.0405 0 0"/>
          <geom class="visual" type="box" size="0.05175 0.0212 0.01425" pos="0.0405 0 0"/>
          <body name="tibia_4" pos="0.081 0 0">
            <inertial pos="0.039 0 -0.03195" mass="0.0911" fullinertia="1.668e-04 1.605e-04 2.741e-05 0 9.703e-06 0"/>
            <joint name="ankle_4" class="ankle"/>
            <geom name="tibia_4_box" class="limb" type="box" size="0.013 0.013 0.079" pos="0.039 0 -0.03195"/>
            <geom name="foot_4" class="foot" pos="0.039 0 -0.11095"/>
          </body>
        </body>
      </body>
      <body name="coxa_5" pos="0.093 0.053 0" euler="0 0 0.7854">
        <inertial pos="0.028 0 0" mass="0.0199" diaginertia="6.158e-06 5.830e-06 5.830e-06"/>
        <joint name="hip_5" class="hip"/>
        <geom name="coxa_5_box" class="limb" type="box" size="0.0305 0.0205 0.0205" pos="0.028 0 0"/>
        <body name="femur_5" pos="0.056 0 0">
          <inertial pos="0.0405 0 0" mass="0.1872" diaginertia="3.154e-05 1.896e-04 1.972e-04"/>
          <joint name="knee_5" class="knee"/>
          <geom name="femur_5_box" class="limb" type="box" size="0.04175 0.0212 0.01425" pos="0.0405 0 0"/>
          <geom class="visual" type="box" size="0.05175 0.0212 0.01425" pos="0.0405 0 0"/>
          <body name="tibia_5" pos="0.081 0 0">
            <inertial pos="0.039 0 -0.03195" mass="0.0911" fullinertia="1.668e-04 1.605e-04 2.741e-05 0 9.703e-06 0"/>
            <joint name="ankle_5" class="ankle"/>
            <geom name="tibia_5_box" class="limb" type="box" size="0.013 0.013 0.079" pos="0.039 0 -0.03195"/>
            <geom name="foot_5" class="foot" pos="0.039 0 -0.11095"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- the contacts the geoms' contype and conaffinity describe (each robot geom with the floor),
       listed as predefined pairs so that mj_collision skips its broad phase (collision=
       "predefined" above; engine/contact_pairs.h checks that the list and the geoms agree).
       MuJoCo's default pair parameters are what these geoms mix to: friction 1 1 0.005 0.0001
       0.0001, condim 3, solref 0.02 1, solimp 0.9 0.95 0.001 0.5 2, margin and gap 0 -->
  <contact>
    <pair geom1="floor" geom2="torso"/>
    <pair geom1="floor" geom2="coxa_0_box"/> <pair geom1="floor" geom2="femur_0_box"/>
    <pair geom1="floor" geom2="tibia_0_box"/> <pair geom1="floor" geom2="foot_0"/>
    <pair geom1="floor" geom2="coxa_1_box"/> <pair geom1="floor" geom2="femur_1_box"/>
    <pair geom1="floor" geom2="tibia_1_box"/> <pair geom1="floor" geom2="foot_1"/>
    <pair geom1="floor" geom2="coxa_2_box"/> <pair geom1="floor" geom2="femur_2_box"/>
    <pair geom1="floor" geom2="tibia_2_box"/> <pair geom1="floor" geom2="foot_2"/>
    <pair geom1="floor" geom2="coxa_3_box"/> <pair geom1="floor" geom2="femur_3_box"/>
    <pair geom1="floor" geom2="tibia_3_box"/> <pair geom1="floor" geom2="foot_3"/>
    <pair geom1="floor" geom2="coxa_4_box"/> <pair geom1="floor" geom2="femur_4_box"/>
    <pair geom1="floor" geom2="tibia_4_box"/> <pair geom1="floor" geom2="foot_4"/>
    <pair geom1="floor" geom2="coxa_5_box"/> <pair geom1="floor" geom2="femur_5_box"/>
    <pair geom1="floor" geom2="tibia_5_box"/> <pair geom1="floor" geom2="foot_5"/>
  </contact>

  <actuator>
    <velocity name="hip_0" joint="hip_0"/>
    <velocity name="knee_0" joint="knee_0"/>
    <velocity name="ankle_0" joint="ankle_0"/>
    <velocity name="hip_1" joint="hip_1"/>
    <velocity name="knee_1" joint="knee_1"/>
    <velocity name="ankle_1" joint="ankle_1"/>
    <velocity name="hip_2" joint="hip_2"/>
    <velocity name="knee_2" joint="knee_2"/>
    <velocity name="ankle_2" joint="ankle_2"/>
    <velocity name="hip_3" joint="hip_3"/>
    <velocity name="knee_3" joint="knee_3"/>
    <velocity name="ankle_3" joint="ankle_3"/>
    <velocity name="hip_4" joint="hip_4"/>
    <velocity name="knee_4" joint="knee_4"/>
    <velocity name="ankle_4" joint="ankle_4"/>
    <velocity name="hip_5" joint="hip_5"/>
    <velocity name="knee_5" joint="knee_5"/>
    <velocity name="ankle_5" joint="ankle_5"/>
  </actuator>
</mujoco>
