<!--
  scene_hanging.xml - the HRP-2 hung in the air by its waist, for actuator
  identification (hrp2-sysid): every joint can swing freely, no contact with
  the ground. The robot is hrp2.xml, included unchanged; the hanger is a
  weld of the waist to the world 1.0 m up (soft, like a crane strap), so the
  state layout (free base first) stays the one of the other scenes.
-->
<mujoco model="hrp2_hanging">
  <include file="hrp2.xml"/>
  <visual>
    <headlight ambient="0.3 0.3 0.3"/>
  </visual>
  <worldbody>
    <light name="sun" pos="0 0 3" dir="0 0 -1" directional="true"/>
  </worldbody>
  <equality>
    <weld name="hanger" body1="waist" relpose="0 0 -1.0 1 0 0 0" solref="0.005 1"/>
  </equality>
</mujoco>
