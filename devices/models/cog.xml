<!-- Cog (MIT humanoid) and its room, for cog::devices::CogSim.
     Frames: x forward from the robot, y to the robot's left, z up; SI units, radians.
     Arms, torso and hand: torque motors (ctrl = delivered torque, N*m; ctrlrange = the
     torque limit). The series-elastic compliance is modelled in code (devices/sea.hpp) as
     a first-order lag between commanded and delivered torque, not as an extra joint.
     Head: position servos (ctrl = target angle, rad), stiff, as on the real MEI boards.
     Mechanical stops: every robot joint is limited="true".
     Collision bits: robot contype 2; hand digits also accept the trainer's finger and thumb (4);
     the room (floor, table) contype 1 / conaffinity 3; the toys contype 1 + 8 / conaffinity 3;
     the person is visual only. A sleeping toy (devices/cog_sim.hpp) is contype 0 /
     conaffinity 2 + 8: only the robot and the awake toys touch it, not the table it lies on.
     22 FSR pads (touch sensors on sites) are grouped into the six tactile channels in code. -->
<mujoco model="cog">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="0.001" gravity="0 0 -9.81" integrator="Euler" jacobian="sparse"/>
  <statistic extent="2" center="0.5 0 1"/>
  <visual>
    <global offwidth="128" offheight="128"/>
    <!-- Spheres, capsules and cylinders drawn with 12 slices and 6 stacks:
         at 128x128 pixels MuJoCo's defaults (28 / 16) only cost llvmpipe time
         (devices_bench BM_RenderOneFrame against BM_RenderOneFrameFineMeshBaseline).
         Each face of a box drawn as one square (numquads 1, MuJoCo's default 4 x 4): under
         directional lights without specular a flat face has one colour at every vertex, so
         the subdivision bought nothing (see the floor below for what changes). -->
    <quality offsamples="0" shadowsize="0" numslices="12" numstacks="6" numquads="1"/>
    <map znear="0.005" zfar="50"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.45 0.45 0.45" specular="0 0 0"/>
  </visual>

  <asset>
    <!-- The room's walls and ceiling, seen as a soft grey gradient. -->
    <texture name="room" type="skybox" builtin="gradient" rgb1="0.82 0.82 0.8" rgb2="0.5 0.5 0.5" width="32" height="32"/>
  </asset>

  <default>
    <joint type="hinge" limited="true" damping="0.5" armature="0.02"/>
    <geom contype="2" conaffinity="0" condim="3" friction="1 0.005 0.0001" rgba="0.62 0.62 0.65 1"/>
    <motor ctrllimited="true"/>
    <site group="4"/>
    <default class="room"><geom contype="1" conaffinity="3"/></default>
    <default class="toy"><geom contype="9" conaffinity="3" condim="6" friction="0.8 0.01 0.002"/></default>
    <default class="digit">
      <geom contype="2" conaffinity="4" rgba="0.22 0.22 0.24 1"/>
      <joint damping="0.01" armature="0.0005"/>
    </default>
    <default class="pad"><site type="box" rgba="0.95 0.85 0.2 0.5" group="4"/></default>
    <default class="visual"><geom contype="0" conaffinity="0" mass="0.001"/></default>
    <default class="head">
      <joint damping="4" armature="0.05"/>
    </default>
    <default class="eye">
      <joint damping="0.2" armature="0.002"/>
    </default>
  </default>

  <worldbody>
    <light name="ceiling" directional="true" pos="0 0 4" dir="0.3 0.2 -1" castshadow="false" diffuse="0.6 0.6 0.6" specular="0 0 0"/>
    <!-- A plane's third size is only its rendering grid: MuJoCo draws the floor as squares of
         twice that side. 0.1 gave 62 x 62 squares (7,688 triangles per frame, about half of a
         frame's cost on llvmpipe); under directional lights without specular every vertex of
         the plane has the same colour, so 2 x 2 squares draw the same floor. With the boxes'
         single squares, over 2,286 wide-camera frames of toys shown to a moving head 701
         frames differ from the subdivided ones in ~5 pixels each: mostly by 1 of 255 where
         llvmpipe's interpolation rounds the other way, and 0.35 pixels a frame at edges. -->
    <geom name="floor" class="room" type="plane" size="6 6 6" rgba="0.15 0.25 0.75 1"/>

    <!-- Cog sits on a fixed pedestal; its waist is the 2-dof hip gimbal. -->
    <geom name="pedestal" class="visual" type="cylinder" size="0.12 0.4" pos="0 0 0.4" rgba="0.3 0.3 0.32 1"/>
    <body name="pelvis" pos="0 0 0.8">
      <!-- hip_a: pitch, + leans forward. hip_b: roll, + leans to the robot's right. -->
      <joint name="hip_a" axis="0 1 0" range="-0.35 0.35" damping="8" armature="0.5"/>
      <joint name="hip_b" axis="1 0 0" range="-0.25 0.25" damping="8" armature="0.5"/>
      <geom name="pelvis" type="box" size="0.1 0.14 0.06" pos="0 0 0.06" mass="4"/>
      <body name="torso" pos="0 0 0.12">
        <!-- yoke: rotation of the shoulder yoke about the vertical, + turns to the left. -->
        <joint name="yoke" axis="0 0 1" range="-1.0 1.0" damping="3" armature="0.2"/>
        <geom name="torso" type="box" size="0.1 0.15 0.18" pos="0 0 0.18" mass="12"/>
        <geom name="yoke_bar" type="capsule" fromto="0 -0.2 0.36 0 0.2 0.36" size="0.04" mass="1"/>

        <!-- Right arm. r_sh_a: flexion (+ raises forward); r_sh_b: abduction (+ raises out to
             the right); r_sh_c: humeral rotation; r_elbow: flexion (0 = straight); r_wr_a:
             wrist flexion; r_wr_b: wrist rotation. -->
        <body name="r_upper_arm" pos="0 -0.22 0.36">
          <joint name="r_sh_a" axis="0 -1 0" range="-0.8 2.4"/>
          <joint name="r_sh_b" axis="-1 0 0" range="-0.2 1.6"/>
          <joint name="r_sh_c" axis="0 0 1" range="-1.3 1.3"/>
          <geom name="r_upper_arm" type="capsule" fromto="0 0 0 0 0 -0.26" size="0.04" mass="1.5"/>
          <body name="r_forearm" pos="0 0 -0.28">
            <joint name="r_elbow" axis="0 -1 0" range="0 2.1" damping="0.3"/>
            <geom name="r_forearm" type="capsule" fromto="0 0 0 0 0 -0.24" size="0.035" mass="1.0"/>
            <body name="r_hand" pos="0 0 -0.26">
              <joint name="r_wr_a" axis="0 -1 0" range="-0.9 0.9" damping="0.1" armature="0.005"/>
              <joint name="r_wr_b" axis="0 0 1" range="-1.3 1.3" damping="0.1" armature="0.005"/>
              <geom name="r_palm" type="box" size="0.04 0.015 0.04" pos="0 0 -0.04" mass="0.3"/>
              <geom name="r_thumb_base" type="box" size="0.01 0.02 0.01" pos="0.022 0.033 -0.06" mass="0.02"/>
              <!-- Thumb and finger are linked on one motor (r_thumb); the finger's joint is
                   slaved to it by the equality "pinch_link". + closes the pinch. -->
              <body name="r_thumb_digit" pos="0.022 0.05 -0.07">
                <joint name="r_thumb" class="digit" axis="-1 0 0" range="-0.3 0.45"/>
                <geom name="r_thumb_digit" class="digit" type="box" size="0.008 0.006 0.028" pos="0 0 -0.028" mass="0.02"/>
              <site name="pad_thumb_inner_0" class="pad" pos="0 -0.0060 -0.0070" size="0.0080 0.004 0.0070"/>
              <site name="pad_thumb_inner_1" class="pad" pos="0 -0.0060 -0.0210" size="0.0080 0.004 0.0070"/>
              <site name="pad_thumb_inner_2" class="pad" pos="0 -0.0060 -0.0350" size="0.0080 0.004 0.0070"/>
              <site name="pad_thumb_inner_3" class="pad" pos="0 -0.0060 -0.0490" size="0.0080 0.004 0.0070"/>
              <site name="pad_thumb_outer_0" class="pad" pos="0 0.0060 -0.0093" size="0.0080 0.004 0.0093"/>
              <site name="pad_thumb_outer_1" class="pad" pos="0 0.0060 -0.0280" size="0.0080 0.004 0.0093"/>
              <site name="pad_thumb_outer_2" class="pad" pos="0 0.0060 -0.0467" size="0.0080 0.004 0.0093"/>
              </body>
              <body name="r_finger_digit" pos="0.022 0 -0.08">
                <joint name="r_finger" class="digit" axis="1 0 0" range="-0.3 0.45"/>
                <geom name="r_finger_digit" class="digit" type="box" size="0.008 0.006 0.03" pos="0 0 -0.03" mass="0.02"/>
              <site name="pad_finger_inner_0" class="pad" pos="0 0.0060 -0.0075" size="0.0080 0.004 0.0075"/>
              <site name="pad_finger_inner_1" class="pad" pos="0 0.0060 -0.0225" size="0.0080 0.004 0.0075"/>
              <site name="pad_finger_inner_2" class="pad" pos="0 0.0060 -0.0375" size="0.0080 0.004 0.0075"/>
              <site name="pad_finger_inner_3" class="pad" pos="0 0.0060 -0.0525" size="0.0080 0.004 0.0075"/>
              <site name="pad_finger_outer_0" class="pad" pos="0 -0.0060 -0.0100" size="0.0080 0.004 0.0100"/>
              <site name="pad_finger_outer_1" class="pad" pos="0 -0.0060 -0.0300" size="0.0080 0.004 0.0100"/>
              <site name="pad_finger_outer_2" class="pad" pos="0 -0.0060 -0.0500" size="0.0080 0.004 0.0100"/>
              </body>
              <!-- Paddle on the second motor, + closes toward the palm side. -->
              <body name="r_paddle_digit" pos="-0.018 0 -0.08">
                <joint name="r_paddle" class="digit" axis="1 0 0" range="-0.2 1.4"/>
                <geom name="r_paddle_digit" class="digit" type="box" size="0.018 0.006 0.035" pos="0 0 -0.035" mass="0.04"/>
              <site name="pad_paddle_inner_0" class="pad" pos="0 0.0060 -0.0070" size="0.0180 0.004 0.0070"/>
              <site name="pad_paddle_inner_1" class="pad" pos="0 0.0060 -0.0210" size="0.0180 0.004 0.0070"/>
              <site name="pad_paddle_inner_2" class="pad" pos="0 0.0060 -0.0350" size="0.0180 0.004 0.0070"/>
              <site name="pad_paddle_inner_3" class="pad" pos="0 0.0060 -0.0490" size="0.0180 0.004 0.0070"/>
              <site name="pad_paddle_inner_4" class="pad" pos="0 0.0060 -0.0630" size="0.0180 0.004 0.0070"/>
              <site name="pad_paddle_outer_0" class="pad" pos="0 -0.0060 -0.0117" size="0.0180 0.004 0.0117"/>
              <site name="pad_paddle_outer_1" class="pad" pos="0 -0.0060 -0.0350" size="0.0180 0.004 0.0117"/>
              <site name="pad_paddle_outer_2" class="pad" pos="0 -0.0060 -0.0583" size="0.0180 0.004 0.0117"/>
              </body>
            </body>
          </body>
        </body>

        <!-- Left arm, mirrored: + l_sh_b raises out to the left; it ends in a paddle. -->
        <body name="l_upper_arm" pos="0 0.22 0.36">
          <joint name="l_sh_a" axis="0 -1 0" range="-0.8 2.4"/>
          <joint name="l_sh_b" axis="1 0 0" range="-0.2 1.6"/>
          <joint name="l_sh_c" axis="0 0 -1" range="-1.3 1.3"/>
          <geom name="l_upper_arm" type="capsule" fromto="0 0 0 0 0 -0.26" size="0.04" mass="1.5"/>
          <body name="l_forearm" pos="0 0 -0.28">
            <joint name="l_elbow" axis="0 -1 0" range="0 2.1" damping="0.3"/>
            <geom name="l_forearm" type="capsule" fromto="0 0 0 0 0 -0.24" size="0.035" mass="1.0"/>
            <body name="l_hand" pos="0 0 -0.26">
              <joint name="l_wr_a" axis="0 -1 0" range="-0.9 0.9" damping="0.1" armature="0.005"/>
              <joint name="l_wr_b" axis="0 0 -1" range="-1.3 1.3" damping="0.1" armature="0.005"/>
              <geom name="l_paddle" type="box" size="0.04 0.012 0.07" pos="0 0 -0.07" mass="0.3"/>
            </body>
          </body>
        </body>

        <!-- Head, 7 dof, position-controlled. neck_lean: + leans forward; neck_pan: + turns
             left; neck_tilt: + looks up; neck_roll: about the forward axis; eye_tilt (shared):
             + up; eye_l_pan / eye_r_pan: + to the left. -->
        <body name="neck" pos="0 0 0.4">
          <joint name="neck_lean" class="head" axis="0 1 0" range="-0.4 0.4"/>
          <geom name="neck" type="capsule" fromto="0 0 0 0 0 0.1" size="0.035" mass="0.5"/>
          <body name="head" pos="0 0 0.12">
            <joint name="neck_pan" class="head" axis="0 0 1" range="-1.2 1.2"/>
            <joint name="neck_tilt" class="head" axis="0 -1 0" range="-0.6 0.6"/>
            <joint name="neck_roll" class="head" axis="1 0 0" range="-0.4 0.4"/>
            <geom name="skull" type="box" size="0.07 0.1 0.08" pos="-0.01 0 0.06" mass="2.0" rgba="0.55 0.55 0.6 1"/>
            <site name="gyro" pos="0.03 0 0.07" size="0.01"/>
            <site name="head_center" pos="0.1 0 0.06" size="0.005"/>
            <body name="eye_bar" pos="0.08 0 0.06">
              <joint name="eye_tilt" class="eye" axis="0 -1 0" range="-0.6 0.6"/>
              <geom name="eye_bar" type="box" size="0.005 0.07 0.005" pos="-0.01 0 0" mass="0.05"/>
              <body name="eye_l" pos="0 0.05 0">
                <joint name="eye_l_pan" class="eye" axis="0 0 1" range="-0.8 0.8"/>
                <geom name="eye_l" type="sphere" size="0.014" mass="0.04" rgba="0.1 0.1 0.1 1"/>
                <camera name="left_wide" pos="0.02 0 -0.01" xyaxes="0 -1 0 0 0 1" fovy="120"/>
                <camera name="left_narrow" pos="0.02 0 0.01" xyaxes="0 -1 0 0 0 1" fovy="15"/>
              </body>
              <body name="eye_r" pos="0 -0.05 0">
                <joint name="eye_r_pan" class="eye" axis="0 0 1" range="-0.8 0.8"/>
                <geom name="eye_r" type="sphere" size="0.014" mass="0.04" rgba="0.1 0.1 0.1 1"/>
                <camera name="right_wide" pos="0.02 0 -0.01" xyaxes="0 -1 0 0 0 1" fovy="120"/>
                <camera name="right_narrow" pos="0.02 0 0.01" xyaxes="0 -1 0 0 0 1" fovy="15"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- The room: a table in front of Cog and its toys. Its near edge (x 0.6) is out of the
         right hand's reach with the torso leant forward: at x 0.45 the babbling and guided
         hand hit it at 0.45-0.52 (hip_a 0.15-0.35), and those touches were rewards. The red ball
         and the green tube lie near that edge, where the head's view of the table finds them. -->
    <body name="table" pos="0.85 0 0">
      <geom name="table_top" class="room" type="box" size="0.25 0.5 0.02" pos="0 0 0.7" rgba="0.55 0.4 0.25 1"/>
      <geom class="visual" type="box" size="0.02 0.02 0.34" pos="0.2 0.45 0.34" rgba="0.45 0.32 0.2 1"/>
      <geom class="visual" type="box" size="0.02 0.02 0.34" pos="0.2 -0.45 0.34" rgba="0.45 0.32 0.2 1"/>
      <geom class="visual" type="box" size="0.02 0.02 0.34" pos="-0.2 0.45 0.34" rgba="0.45 0.32 0.2 1"/>
      <geom class="visual" type="box" size="0.02 0.02 0.34" pos="-0.2 -0.45 0.34" rgba="0.45 0.32 0.2 1"/>
    </body>
    <body name="red_ball" pos="0.65 -0.2 0.755">
      <freejoint name="red_ball"/>
      <geom name="red_ball" class="toy" type="sphere" size="0.035" mass="0.1" rgba="0.9 0.05 0.05 1"/>
    </body>
    <body name="green_tube" pos="0.7 0.15 0.78">
      <freejoint name="green_tube"/>
      <geom name="green_tube" class="toy" type="cylinder" size="0.02 0.06" mass="0.08" rgba="0.1 0.75 0.15 1"/>
    </body>
    <body name="yellow_block" pos="0.9 -0.35 0.75">
      <freejoint name="yellow_block"/>
      <geom name="yellow_block" class="toy" type="box" condim="3" size="0.03 0.03 0.03" mass="0.1" rgba="0.95 0.85 0.1 1"/>
    </body>
    <body name="purple_cube" pos="0.95 0.35 0.745">
      <freejoint name="purple_cube"/>
      <geom name="purple_cube" class="toy" type="box" condim="3" size="0.025 0.025 0.025" mass="0.08" rgba="0.55 0.15 0.7 1"/>
    </body>

    <!-- The person who walks about (moved along a path by the trainer). -->
    <body name="person" mocap="true" pos="2.2 0.8 0" quat="0 0 0 1">
      <geom name="person_legs_l" class="visual" type="capsule" fromto="0 0.09 0.05 0 0.09 0.85" size="0.06" rgba="0.2 0.2 0.25 1"/>
      <geom name="person_legs_r" class="visual" type="capsule" fromto="0 -0.09 0.05 0 -0.09 0.85" size="0.06" rgba="0.2 0.2 0.25 1"/>
      <geom name="person_torso" class="visual" type="capsule" fromto="0 0 0.95 0 0 1.4" size="0.17" rgba="0.35 0.4 0.45 1"/>
      <geom name="person_arm_l" class="visual" type="capsule" fromto="0 0.22 1.42 0.05 0.26 1.0" size="0.04" rgba="0.35 0.4 0.45 1"/>
      <geom name="person_arm_r" class="visual" type="capsule" fromto="0 -0.22 1.42 0.05 -0.26 1.0" size="0.04" rgba="0.35 0.4 0.45 1"/>
      <geom name="person_head" class="visual" type="sphere" size="0.11" pos="0 0 1.66" rgba="0.87 0.65 0.52 1"/>
      <geom name="person_hand_l" class="visual" type="sphere" size="0.045" pos="0.05 0.26 0.95" rgba="0.87 0.65 0.52 1"/>
      <geom name="person_hand_r" class="visual" type="sphere" size="0.045" pos="0.05 -0.26 0.95" rgba="0.87 0.65 0.52 1"/>
    </body>

    <!-- The trainer's effectors (devices/trainer.hpp). Parked out of view when idle. -->
    <body name="trainer_finger" pos="-2 -2 0.05">
      <freejoint name="trainer_finger"/>
      <!-- Frictionless (condim 1, priority over the pads' condim 3): the trainer holds its
           finger on the pad in code, and friction on a 5e-7 kg·m² sphere spun it up until
           the solver failed (QACC blow-up, which makes MuJoCo reset the whole sim). -->
      <geom name="trainer_finger" type="sphere" size="0.008" mass="0.02" contype="4" conaffinity="0" condim="1" priority="1" rgba="0.87 0.65 0.52 1"/>
    </body>
    <!-- The trainer's thumb, the finger's twin (the same collision bits, frictionless contact
         and priority): a squeeze presses one pad with each, a tap uses the finger alone. -->
    <body name="trainer_thumb" pos="-2 -2.1 0.05">
      <freejoint name="trainer_thumb"/>
      <geom name="trainer_thumb" type="sphere" size="0.008" mass="0.02" contype="4" conaffinity="0" condim="1" priority="1" rgba="0.87 0.65 0.52 1"/>
    </body>
    <body name="trainer_grip" mocap="true" pos="-3 0 0.5">
      <geom name="trainer_grip" class="visual" type="sphere" size="0.03" rgba="0.87 0.65 0.52 1"/>
    </body>
    <!-- The trainer's other hand on the forearm while it guides an arm: welded at the hand
         alone, the weak wrist took up the difference and the shoulder and elbow stopped short
         of the guided angles (0.17 rad on r_sh_a, 0.3 on r_elbow for an arm raised back and out). -->
    <body name="trainer_forearm_grip" mocap="true" pos="-3 -0.5 0.5">
      <geom name="trainer_forearm_grip" class="visual" type="sphere" size="0.03" rgba="0.87 0.65 0.52 1"/>
    </body>
    <body name="trainer_present" mocap="true" pos="-3 1 0.5">
      <geom name="trainer_present_hand" class="visual" type="sphere" size="0.035" pos="0 0 -0.08" rgba="0.87 0.65 0.52 1"/>
    </body>
  </worldbody>

  <equality>
    <joint name="pinch_link" joint1="r_finger" joint2="r_thumb" polycoef="0 1 0 0 0"/>
    <weld name="grab_r_hand" body1="trainer_grip" body2="r_hand" active="false" relpose="0 0 0 1 0 0 0"/>
    <weld name="grab_l_hand" body1="trainer_grip" body2="l_hand" active="false" relpose="0 0 0 1 0 0 0"/>
    <weld name="grab_r_forearm" body1="trainer_forearm_grip" body2="r_forearm" active="false" relpose="0 0 0 1 0 0 0"/>
    <weld name="grab_l_forearm" body1="trainer_forearm_grip" body2="l_forearm" active="false" relpose="0 0 0 1 0 0 0"/>
    <weld name="present_red_ball" body1="trainer_present" body2="red_ball" active="false" relpose="0 0 0 1 0 0 0"/>
    <weld name="present_green_tube" body1="trainer_present" body2="green_tube" active="false" relpose="0 0 0 1 0 0 0"/>
    <weld name="present_yellow_block" body1="trainer_present" body2="yellow_block" active="false" relpose="0 0 0 1 0 0 0"/>
    <weld name="present_purple_cube" body1="trainer_present" body2="purple_cube" active="false" relpose="0 0 0 1 0 0 0"/>
  </equality>

  <actuator>
    <!-- Torque motors: ctrl is the delivered (post-SEA) torque in N*m; ctrlrange = limit. -->
    <motor name="r_sh_a" joint="r_sh_a" ctrlrange="-20 20"/>
    <motor name="r_sh_b" joint="r_sh_b" ctrlrange="-20 20"/>
    <motor name="r_sh_c" joint="r_sh_c" ctrlrange="-10 10"/>
    <motor name="r_elbow" joint="r_elbow" ctrlrange="-10 10"/>
    <motor name="r_wr_a" joint="r_wr_a" ctrlrange="-3 3"/>
    <motor name="r_wr_b" joint="r_wr_b" ctrlrange="-3 3"/>
    <motor name="l_sh_a" joint="l_sh_a" ctrlrange="-20 20"/>
    <motor name="l_sh_b" joint="l_sh_b" ctrlrange="-20 20"/>
    <motor name="l_sh_c" joint="l_sh_c" ctrlrange="-10 10"/>
    <motor name="l_elbow" joint="l_elbow" ctrlrange="-10 10"/>
    <motor name="l_wr_a" joint="l_wr_a" ctrlrange="-3 3"/>
    <motor name="l_wr_b" joint="l_wr_b" ctrlrange="-3 3"/>
    <motor name="r_thumb" joint="r_thumb" ctrlrange="-0.5 0.5"/>
    <motor name="r_paddle" joint="r_paddle" ctrlrange="-0.5 0.5"/>
    <motor name="hip_a" joint="hip_a" ctrlrange="-150 150"/>
    <motor name="hip_b" joint="hip_b" ctrlrange="-150 150"/>
    <motor name="yoke" joint="yoke" ctrlrange="-40 40"/>
    <!-- Head position servos: ctrl is the target angle (rad); kp in N*m/rad. -->
    <position name="neck_pan" joint="neck_pan" kp="300" ctrllimited="true" ctrlrange="-1.2 1.2" forcelimited="true" forcerange="-30 30"/>
    <position name="neck_tilt" joint="neck_tilt" kp="300" ctrllimited="true" ctrlrange="-0.6 0.6" forcelimited="true" forcerange="-30 30"/>
    <position name="neck_roll" joint="neck_roll" kp="300" ctrllimited="true" ctrlrange="-0.4 0.4" forcelimited="true" forcerange="-30 30"/>
    <position name="neck_lean" joint="neck_lean" kp="500" ctrllimited="true" ctrlrange="-0.4 0.4" forcelimited="true" forcerange="-50 50"/>
    <position name="eye_tilt" joint="eye_tilt" kp="5" ctrllimited="true" ctrlrange="-0.6 0.6" forcelimited="true" forcerange="-2 2"/>
    <position name="eye_l_pan" joint="eye_l_pan" kp="2" ctrllimited="true" ctrlrange="-0.8 0.8" forcelimited="true" forcerange="-1 1"/>
    <position name="eye_r_pan" joint="eye_r_pan" kp="2" ctrllimited="true" ctrlrange="-0.8 0.8" forcelimited="true" forcerange="-1 1"/>
  </actuator>

  <sensor>
    <touch name="pad_thumb_inner_0" site="pad_thumb_inner_0"/>
    <touch name="pad_thumb_inner_1" site="pad_thumb_inner_1"/>
    <touch name="pad_thumb_inner_2" site="pad_thumb_inner_2"/>
    <touch name="pad_thumb_inner_3" site="pad_thumb_inner_3"/>
    <touch name="pad_thumb_outer_0" site="pad_thumb_outer_0"/>
    <touch name="pad_thumb_outer_1" site="pad_thumb_outer_1"/>
    <touch name="pad_thumb_outer_2" site="pad_thumb_outer_2"/>
    <touch name="pad_finger_inner_0" site="pad_finger_inner_0"/>
    <touch name="pad_finger_inner_1" site="pad_finger_inner_1"/>
    <touch name="pad_finger_inner_2" site="pad_finger_inner_2"/>
    <touch name="pad_finger_inner_3" site="pad_finger_inner_3"/>
    <touch name="pad_finger_outer_0" site="pad_finger_outer_0"/>
    <touch name="pad_finger_outer_1" site="pad_finger_outer_1"/>
    <touch name="pad_finger_outer_2" site="pad_finger_outer_2"/>
    <touch name="pad_paddle_inner_0" site="pad_paddle_inner_0"/>
    <touch name="pad_paddle_inner_1" site="pad_paddle_inner_1"/>
    <touch name="pad_paddle_inner_2" site="pad_paddle_inner_2"/>
    <touch name="pad_paddle_inner_3" site="pad_paddle_inner_3"/>
    <touch name="pad_paddle_inner_4" site="pad_paddle_inner_4"/>
    <touch name="pad_paddle_outer_0" site="pad_paddle_outer_0"/>
    <touch name="pad_paddle_outer_1" site="pad_paddle_outer_1"/>
    <touch name="pad_paddle_outer_2" site="pad_paddle_outer_2"/>
    <gyro name="head_gyro" site="gyro"/>
  </sensor>
</mujoco>
