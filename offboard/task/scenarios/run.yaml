# make run, the main job: whole-body reaching with balance on the wall clock,
# three processes as on the robot: hrp2-sim (the MuJoCo plant at 1 kHz,
# playing the hardware), hrp2-rt driving it through shared memory (as it
# drives the CAN drives), hrp2-mpc over DDS. The realistic robot (servo
# gains, mass, friction, sensor errors, a latency the solver does not know),
# its base from the onboard estimator, the solver on the model identified on
# it. The right hand reaches for a target that holds, circles (5 cm, 8 s a
# turn) and holds again for the last 4 s.
scenario: run
description: "make run: the realistic robot in hrp2-sim, hrp2-rt over shared memory, hrp2-mpc over DDS"
task: whole_body_reaching
clock: wallclock
duration: 20
tau_ms: 60
robot: {plant: realistic, path: shm, model: ../../model/identified/realistic.yaml}
targets:
  points:
    - {t: 0, name: right_hand, at: [0.300, -0.300, 0.800]}
    - {circle: {name: right_hand, from: 4, to: -4, centre: [0.30, -0.25, 0.85], radius: 0.05, step: 0.1, period: 8}}
