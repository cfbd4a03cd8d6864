<!--
  hand_targets.xml - mocap markers for the hand targets of the reaching tasks.

  Owns two mocap bodies (target_right_hand, target_left_hand) with a small
  non-colliding sphere each. The solver's task moves them (d->mocap_pos);
  the physics never touches them. Placed at the hands' half-sitting position.
-->
<mujoco>
  <worldbody>
    <body name="target_right_hand" mocap="true" pos="0.073 -0.349 0.589">
      <geom name="target_right_hand" class="marker" type="sphere" size="0.025" rgba="1 0.2 0.2 0.6"/>
    </body>
    <body name="target_left_hand" mocap="true" pos="0.073 0.349 0.589">
      <geom name="target_left_hand" class="marker" type="sphere" size="0.025" rgba="0.2 0.4 1 0.6"/>
    </body>
  </worldbody>
</mujoco>
