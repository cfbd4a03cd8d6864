# Step to reach (issue 21, experiment 1): the right hand's target is 1.0 m
# ahead of the feet at 0.9 m, beyond the standing reach
# (standing_reach_far: the same target without stepping, the robot falls);
# the task steps both feet 0.25 m forward first (right, then left), then
# reaches.
scenario: step_to_reach
description: "step forward with the right foot, then reach 1.0 m ahead (issue 21, experiment 1)"
task: step_to_reach
duration: 9
targets: {send: false, from_task: true}
criteria:
  # The judge's foot slip is each sole's largest move from where it
  # started: the planned 0.25 m step is in it. Until the judge holds the
  # feet against the contact schedule (the footholds the plan puts them
  # on, slip only while a foot is meant to be still), this bound only says
  # no foot went further than the step and 2 cm.
  foot_slip_cm: 27
