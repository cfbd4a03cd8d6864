# A stall of the link in lockstep (issue 13): for 1.9 s (just short of T2 = 2 s) of simulated time
# from 4.5 s no policy reaches the robot (hrp2-rt --link-outage, repeatable).
# The runtime holds, resumes by itself and the experiment passes.
scenario: pause_1900ms
description: "whole_body through a 1.9 s link outage at 4.5 s (lockstep): hold, then resume"
extends: whole_body
faults:
  - {link_outage: {at: 4.5, ms: 1900}}
criteria: {outage: resume}
