# (c) Multi-contact (paper V-C, Fig. 1): the four-phase cost sequence of the
# task moves only the hand targets: the right hand over the table, then onto
# it (its target is under the top, so it presses), then the left hand to a
# ball in front. The targets judged are the task's own phase targets.
scenario: multi_contact
description: "(c) lean on the table with the right hand, reach a ball with the left (paper V-C)"
task: multi_contact
duration: 6.5
targets: {send: false, from_task: true}
criteria:
  # The first right-hand point is a waypoint over the table edge and the
  # second is under the table top by design: judged by contact force instead.
  unreachable: [right_hand@0, right_hand@1.5]
  contact: {right_hand: 10}
