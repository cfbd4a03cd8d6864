<!--
  scene_table.xml - the paper's multi-contact scene: the HRP-2 on a flat
  floor with a table in front of it, within reach of the right hand.

  Owns the world around the robot only: floor, light, the table, hand-target
  markers. Table top: 0.70 m high, near edge 0.33 m in front of the waist,
  centred 0.25 m to the robot's right (a half-sitting right hand is at about
  0.58 m height, the shoulder at 1.18 m, the arm 0.62 m long).
-->
<mujoco model="hrp2_table">
  <include file="hrp2.xml"/>
  <include file="hand_targets.xml"/>
  <visual>
    <headlight ambient="0.3 0.3 0.3"/>
  </visual>
  <worldbody>
    <light name="sun" pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="5 5 0.1" rgba="0.6 0.65 0.6 1"/>
    <body name="table" pos="0.53 -0.25 0">
      <geom name="table_top" type="box" pos="0 0 0.68" size="0.2 0.3 0.02" rgba="0.55 0.4 0.25 1"/>
      <geom name="table_leg1" type="capsule" fromto="0.17 0.27 0 0.17 0.27 0.66" size="0.02" rgba="0.45 0.3 0.2 1"/>
      <geom name="table_leg2" type="capsule" fromto="-0.17 0.27 0 -0.17 0.27 0.66" size="0.02" rgba="0.45 0.3 0.2 1"/>
      <geom name="table_leg3" type="capsule" fromto="0.17 -0.27 0 0.17 -0.27 0.66" size="0.02" rgba="0.45 0.3 0.2 1"/>
      <geom name="table_leg4" type="capsule" fromto="-0.17 -0.27 0 -0.17 -0.27 0.66" size="0.02" rgba="0.45 0.3 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
