# A stall longer than T2 = 2 s in lockstep: 2.5 s without a policy from
# 4.5 s. The runtime holds, then falls back, and stays there until re-armed
# even when policies come again.
scenario: pause_past_t2
description: "whole_body through a 2.5 s link outage (past T2): hold, then the fallback stays"
extends: whole_body
faults:
  - {link_outage: {at: 4.5, ms: 2500}}
criteria: {outage: fallback}
