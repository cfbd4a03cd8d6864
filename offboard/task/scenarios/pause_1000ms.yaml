# A stall of the link in lockstep (issue 13): for 1 s of simulated time
# from 4.5 s no policy reaches the robot (hrp2-rt --link-outage, repeatable).
# The runtime holds, resumes by itself and the experiment passes.
scenario: pause_1000ms
description: "whole_body through a 1 s link outage at 4.5 s (lockstep): hold, then resume"
extends: whole_body
faults:
  - {link_outage: {at: 4.5, ms: 1000}}
criteria: {outage: resume}
