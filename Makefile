# kgrasp: the two commands of the README, plus bench.
#   make demo   install missing Debian packages, build, build the shipped
#               objects' bundles, run the grasping pipeline, print a summary
#   make test   install, build, run the whole test suite through ctest
#   make bench  install, build, run every benchmark (figures to out/bench/)
#   make check-sanitize  build with ASan + UBSan (clang) and run the whole test suite
#   make fuzz   build the libFuzzer targets (clang) and run each for FUZZ_SECONDS
#   make ros-demo  install, build, run 20 episodes over ROS (roscore of its own) and the
#               same episodes in-process, print both
BUILD ?= build
JOBS ?= $(shell nproc)
KGRASP := $(BUILD)/kgrasp
OUT ?= out

.PHONY: all deps configure build test check-sanitize demo bench fuzz ros-demo clean
FUZZ_SECONDS ?= 60

all: build

deps:
	@./scripts/install_deps.sh

$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

configure: $(BUILD)/build.ninja

build: deps configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

demo: build
	./scripts/demo.sh $(KGRASP) $(OUT)

bench: build
	./scripts/bench.sh $(KGRASP) $(OUT)/bench

check-sanitize: deps
	./scripts/check_sanitize.sh

ros-demo: build
	./scripts/ros_demo.sh $(KGRASP) $(OUT)

fuzz: deps
	./scripts/fuzz.sh $(FUZZ_SECONDS) $(OUT)/fuzz

clean:
	rm -rf $(BUILD) build-fuzz $(OUT)
