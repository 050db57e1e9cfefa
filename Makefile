# frontmesh: the commands a user needs. See README.md.
#   make demo    install missing packages, build Release, mesh examples/naca0012.geo
#   make test    build with AddressSanitizer + UBSan and run every GoogleTest program (ctest),
#                then build Release and run the Python tests (pytest) against it
#   make build   Release build only (build/release: library, command line, Python module)
#   make python  the Python module only (build/release/python; or: pip install --no-build-isolation .)
#   make bench   benchmarks (build/bench)

JOBS ?= $(shell nproc)
RELEASE := build/release
ASAN := build/asan
BENCH := build/bench

.PHONY: all demo build python test test-asan test-python deps deps-test bench clean

all: build

deps:
	@scripts/deps.sh build

deps-test:
	@scripts/deps.sh test

$(RELEASE)/build.ninja:
	cmake --preset release >/dev/null

build: deps $(RELEASE)/build.ninja
	cmake --build $(RELEASE) -j $(JOBS)

demo: build
	@mkdir -p out
	$(RELEASE)/frontmesh examples/naca0012.geo -o out/naca0012.msh --report out/naca0012.json \
	  --plot out/naca0012.png --plot-quality out/naca0012_quality.png
	$(RELEASE)/frontmesh examples/naca0012.geo -o out/naca0012_leading_edge.msh -q \
	  --plot out/naca0012_leading_edge.png --plot-window -0.1,-0.1,0.2,0.1
	@echo "wrote out/naca0012.msh, out/naca0012.json and pictures out/naca0012*.png"

$(ASAN)/build.ninja:
	cmake --preset asan >/dev/null

test-asan: deps-test $(ASAN)/build.ninja
	cmake --build $(ASAN) -j $(JOBS)
	ctest --test-dir $(ASAN) --output-on-failure -j $(JOBS) --timeout 900

python: deps $(RELEASE)/build.ninja
	cmake --build $(RELEASE) --target python -j $(JOBS)
	@echo "the module is in $(RELEASE)/python: PYTHONPATH=$(CURDIR)/$(RELEASE)/python /usr/bin/python3 -c 'import frontmesh'"

test-python: deps-test build
	PYTHONPATH=$(CURDIR)/$(RELEASE)/python FRONTMESH_CLI=$(CURDIR)/$(RELEASE)/frontmesh \
	  /usr/bin/python3 -m pytest tests/python -q

test: test-asan test-property fuzz-smoke test-python

# Robustness (docs/robustness.md). The property test on random domains from a Release build
# (PROPERTY_COUNT models, seeds 1..); `make soak` runs SOAK_COUNT more from SOAK_FIRST_SEED.
# libFuzzer targets (fuzz/) built with clang under ASan + UBSan: `make fuzz` runs each for
# FUZZ_SECONDS; `make fuzz-smoke` replays fuzz/corpus and runs each for FUZZ_SMOKE_SECONDS (30).
PROPERTY := build/property
FUZZ := build/fuzz
PROPERTY_COUNT ?= 10000
SOAK_COUNT ?= 200000
SOAK_FIRST_SEED ?= 1000001
FUZZ_SECONDS ?= 300
FUZZ_SMOKE_SECONDS ?= 30
FUZZ_TARGETS := geo_reader mesh_model expression
FUZZ_FLAGS := -timeout=30 -rss_limit_mb=2560 -print_final_stats=1
.PHONY: test-property soak fuzz-build fuzz fuzz-smoke

$(PROPERTY)/build.ninja:
	cmake -S . -B $(PROPERTY) -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null

test-property soak: deps-test $(PROPERTY)/build.ninja
	cmake --build $(PROPERTY) --target test_property -j $(JOBS)
	FRONTMESH_PROPERTY_COUNT=$(if $(filter soak,$@),$(SOAK_COUNT),$(PROPERTY_COUNT)) \
	  FRONTMESH_PROPERTY_FIRST_SEED=$(if $(filter soak,$@),$(SOAK_FIRST_SEED),1) \
	  ctest --test-dir $(PROPERTY) -R '^(Shards/)?RandomDomains' -j $(JOBS) --output-on-failure --timeout 3600

$(FUZZ)/build.ninja:
	cmake -S fuzz -B $(FUZZ) -G Ninja -DCMAKE_CXX_COMPILER=clang++ >/dev/null

fuzz-build: deps-test $(FUZZ)/build.ninja
	cmake --build $(FUZZ) -j $(JOBS)

# New inputs go to $(FUZZ)/corpus/<target> (the first folder), never into fuzz/corpus.
fuzz fuzz-smoke: fuzz-build
	set -e; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ)/corpus/$$t $(FUZZ)/artifacts; \
	  $(FUZZ)/fuzz_$$t $(FUZZ_FLAGS) fuzz/corpus/$$t/*; \
	  $(FUZZ)/fuzz_$$t $(FUZZ_FLAGS) -artifact_prefix=$(FUZZ)/artifacts/$$t- \
	    -max_total_time=$(if $(filter fuzz,$@),$(FUZZ_SECONDS),$(FUZZ_SMOKE_SECONDS)) $(FUZZ)/corpus/$$t fuzz/corpus/$$t; \
	done

# Adaptive remeshing example (examples/adapt/README.md): potential flow around the NACA0012 in
# dolfinx (python3-dolfinx), three cycles; table in examples/adapt/results.md, meshes, size files
# and pictures in out/adapt/.
.PHONY: adapt-example
adapt-example: build
	PYTHONPATH=$(CURDIR)/$(RELEASE)/python FRONTMESH_CLI=$(CURDIR)/$(RELEASE)/frontmesh \
	  /usr/bin/python3 examples/adapt/adapt.py --out out/adapt --plot --results examples/adapt/results.md

bench: deps
	scripts/deps.sh bench
	cmake --preset bench >/dev/null
	cmake --build $(BENCH) -j $(JOBS)

clean:
	rm -rf build out
