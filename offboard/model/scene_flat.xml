<!--
  scene_flat.xml - the HRP-2 on a flat floor (standing, reaching).

  Owns the world around the robot only: floor, light, hand-target markers.
  The robot is hrp2.xml, included unchanged.
-->
<mujoco model="hrp2_flat">
  <include file="hrp2.xml"/>
  <include file="hand_targets.xml"/>
  <visual>
    <headlight ambient="0.3 0.3 0.3"/>
  </visual>
  <worldbody>
    <light name="sun" pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="5 5 0.1" rgba="0.6 0.65 0.6 1"/>
  </worldbody>
</mujoco>
