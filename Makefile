# The front door. `make run` runs the main job, `make test` every test; both
# install what is missing first (toolchain/deps.sh, idempotent).
#
#   make deps        install missing Debian packages (nothing if all present)
#   make / build     configure and build into build/
#   make test        deps + build + ctest (all but label slow), ThreadSanitizer, fuzz corpora, aarch64 cross tests
#   make test-slow   the slow cases: identifying the realistic robot, the experiments on its model, sysid on all 30 joints
#   make test-tsan   the concurrency tests under ThreadSanitizer (build-tsan/)
#   make cross       cross-build the onboard targets into build-aarch64/, test under qemu
#   make run         the main job (see README.md): the realistic robot, the onboard estimator, the solver on the
#                    shipped identified model; RUN_PLANT=nominal, RUN_MODEL=identify|nominal|FILE; a live view
#                    opens with a display (VIEW=0: off)
#   make hil         the paper's experiments, lockstep and wall clock (RESULT lines)
#   make hil-repeat  each wall-clock experiment RUNS times (20) on both plants: pass rates (BUSY=1: beside a busy loop)
#   make studies     the paper's studies, tables in out/studies/studies.md (STUDIES=123456: and the lag sweep, the pushes)
#   make soak        10 min at 1 kHz beside cyclictest (SOAK_SECONDS)
#   make bench       benchmarks (RESULT lines)
#   make jitter      RT loop vs cyclictest latency (RESULT lines)
#   make fuzz        every libFuzzer harness for FUZZ_SECONDS (RESULT fuzz lines; build-fuzz/, clang)
#   make test-fuzz   the fuzz tree's ctest: each harness over its corpus, then a few seconds more
SHELL := /bin/bash
JOBS  ?= $(shell nproc)
BUILD ?= build
CMAKE_FLAGS ?=
CTEST_FLAGS ?= --output-on-failure

RUN_SECONDS ?= 20
# make run RUN_PAUSE=9:1000: stall the solver (SIGSTOP) 9 s in for 1000 ms, then SIGCONT
RUN_PAUSE ?=
VIEW ?= 1
# The robot make run simulates: realistic (servo gains, mass, friction,
# sensor errors, latency the solver does not know) or nominal (the model).
RUN_PLANT ?= realistic
# The solver's model: empty for the scenario's (on the realistic robot the
# shipped offboard/model/identified/realistic.yaml, whose header says the
# command that made it; on the nominal one the nominal model), a file
# hrp2-sysid wrote, `identify` to identify the plant now (minutes), or `nominal`.
RUN_MODEL ?=
JITTER_SECONDS ?= 10
SOAK_SECONDS ?= 600
FUZZ_SECONDS ?= 60
FUZZ_JOBS ?= $(JOBS)

.PHONY: all deps build test test-unit test-slow test-tsan test-fuzz fuzz fuzz-build cross run hil hil-repeat studies soak bench jitter clean

all: build

deps:
	@bash toolchain/deps.sh

build: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 || { cat $(BUILD).configure.log; exit 1; }
	@cmake --build $(BUILD) -j $(JOBS)

test-unit: build
	cd $(BUILD) && ctest -j $(JOBS) -LE slow $(CTEST_FLAGS)

# What make test leaves out for time: the identification of the realistic
# robot (minutes of CPU) and the experiments planned on its model.
test-slow: build
	cd $(BUILD) && HRP2_TEST_SLOW=1 ctest -j $(JOBS) $(CTEST_FLAGS) -L 'slow|sysid'

test: test-unit test-tsan test-fuzz cross

# The fuzz tree: clang-14 with ASan + UBSan + libFuzzer, only the libraries
# the harnesses need (tests/fuzz). ctest runs each harness over its seeds and
# regression inputs, then HRP2_FUZZ_CTEST_SECONDS of mutation.
fuzz-build: deps
	@cmake -S . -B build-fuzz -DHRP2_FUZZ=ON -DHRP2_WERROR=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 $(CMAKE_FLAGS) > build-fuzz.configure.log 2>&1 \
	  || { cat build-fuzz.configure.log; exit 1; }
	@cmake --build build-fuzz -j $(JOBS)

test-fuzz: fuzz-build
	cd build-fuzz && ctest -j $(JOBS) $(CTEST_FLAGS) -L fuzz

# Every harness for FUZZ_SECONDS (default 60), FUZZ_JOBS at a time: RESULT fuzz lines.
fuzz: fuzz-build
	bash tests/fuzz/run_fuzz.sh build-fuzz $(FUZZ_SECONDS) $(FUZZ_JOBS)

# Onboard-only tree with -fsanitize=thread: the lock-free primitives, the
# runtime's threads and the CAN master. Cyclone and MuJoCo are not
# instrumented (false reports), so DDS and the offboard half are out.
test-tsan: deps
	@cmake -S . -B build-tsan -DHRP2_SANITIZE=thread -DHRP2_OFFBOARD=OFF -DHRP2_WITH_DDS=OFF -DHRP2_WITH_CAN=ON \
	  -DHRP2_BENCH=OFF > build-tsan.configure.log 2>&1 || { cat build-tsan.configure.log; exit 1; }
	@cmake --build build-tsan -j $(JOBS)
	cd build-tsan && TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" ctest -j $(JOBS) $(CTEST_FLAGS) -L '^(rt|runtime|policy|can)$$'

cross: deps
	@cmake -S . -B build-aarch64 -DCMAKE_TOOLCHAIN_FILE=toolchain/aarch64-linux-gnu.cmake \
	  -DHRP2_OFFBOARD=OFF -DHRP2_BENCH=OFF > build-aarch64.configure.log 2>&1 || { cat build-aarch64.configure.log; exit 1; }
	@cmake --build build-aarch64 -j $(JOBS)
	cd build-aarch64 && ctest -j $(JOBS) $(CTEST_FLAGS)

LAUNCH = $(BUILD)/offboard/launch/hrp2-launch
RUNS ?= 20

# The main job: the simulated robot (hrp2-sim + hrp2-rt over shared memory)
# and hrp2-mpc over DDS, whole-body reaching for a moving target
# (hrp2-launch main: the scenario offboard/task/scenarios/run.yaml).
run: build
	$(LAUNCH) main --out out/run --seconds $(RUN_SECONDS) --plant $(RUN_PLANT) --view $(VIEW) \
	  $(if $(RUN_MODEL),--model $(RUN_MODEL)) $(if $(RUN_PAUSE),--pause $(RUN_PAUSE))

# The paper's experiments, lockstep and wall clock, on both plants (the
# realistic one with the solver on its identified model), then whole-body
# over CAN; RESULT lines and figures.
# (Both commands run whatever the first one's runs gave; the exit status says if any failed.)
hil: build
	@rc=0; \
	$(LAUNCH) run upper_body whole_body multi_contact --clock lockstep,wallclock --plant nominal,realistic --model auto \
	  --figures --out out/hil || rc=1; \
	$(LAUNCH) run whole_body --clock wallclock --robot can --plant nominal,realistic --model auto --figures --out out/hil/can || rc=1; \
	exit $$rc

# Pass rates: every wall-clock experiment RUNS times on both plants, and
# whole-body over CAN (RESULT pass-rate lines; not part of make test: time).
# BUSY=1: with one busy loop competing for the cores (a machine not idle).
BUSY ?= 0
hil-repeat: build
	@rc=0; \
	$(LAUNCH) run upper_body whole_body multi_contact --clock wallclock --plant nominal,realistic --model auto \
	  --repeat $(RUNS) --busy $(BUSY) --out out/hil-repeat$(if $(filter-out 0,$(BUSY)),-busy$(BUSY)) || rc=1; \
	$(LAUNCH) run whole_body --clock wallclock --robot can --plant nominal,realistic --model auto --repeat $(RUNS) \
	  --busy $(BUSY) --out out/hil-repeat$(if $(filter-out 0,$(BUSY)),-busy$(BUSY))/can || rc=1; \
	exit $$rc

# The paper's studies (state prediction, state update, tracking modes,
# model mismatch) in lockstep: out/studies/studies.md and figures;
# STUDIES=5 is the lag sweep, 6 the pushes while tracking (STUDIES=123456: all).
STUDIES ?= 1234
studies: build
	$(LAUNCH) studies out/studies --only $(STUDIES)

# 10 minutes at 1 kHz on the wall clock beside cyclictest (issue 7 §5).
soak: build
	bash tests/jitter/soak.sh $(BUILD)/rt/app/hrp2-rt --seconds $(SOAK_SECONDS)

# Each benchmark prints its own RESULT lines (see README.md, Figures).
bench: build
	$(BUILD)/tests/bench/rt_bench
	$(BUILD)/tests/solver/solver_bench --threads=1,2
	$(BUILD)/tests/can/hrp2-can-bench
	$(BUILD)/tests/dds/hrp2-dds-bench
	$(BUILD)/tests/sim/sim_speed_bench
	$(BUILD)/offboard/sysid/hrp2-sysid check

jitter: build
	bash tests/jitter/jitter.sh $(BUILD)/rt/app/hrp2-rt --seconds $(JITTER_SECONDS)

clean:
	rm -rf build build-tsan build-aarch64 build-fuzz out *.configure.log
