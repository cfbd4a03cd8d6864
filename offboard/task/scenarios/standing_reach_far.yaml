# The right hand's target of step_to_reach (1.0 m ahead of the feet at
# 0.9 m) for the whole-body reaching task standing, without a step: the
# evidence that the target is beyond the standing reach. This run FAILS by
# design (lockstep, nominal: the robot leans, the capture point leaves the
# feet and it falls; 0.95 m is still reached standing, at 2.1 cm).
scenario: standing_reach_far
description: "whole-body reaching of step_to_reach's target standing: beyond the standing reach, it falls (fails by design)"
extends: whole_body
targets:
  points:
    - {t: 0, name: right_hand, at: [1.00, -0.25, 0.90]}
