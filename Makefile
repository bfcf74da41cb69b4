# Cushion -- build, test, run.  See README.md.
#
#   make           build ./cushion
#   make run       install missing Debian packages, build, run the main job on the bundled example
#   make test      build and run the test suite (last line: "N passed, N failed")
#   make sanitize  the whole suite under AddressSanitizer + UndefinedBehaviorSanitizer
#   make bench     benchmark figures (never asserted by tests)
#   make fuzz      libFuzzer on every input loader, FUZZ_SECONDS each (clang; tests/fuzz/README)

CC      ?= cc
PKGS    := gsl nlopt cairo pangocairo fontconfig yaml-0.1
DEBS    := libgsl-dev libnlopt-dev libcairo2-dev libpango1.0-dev libyaml-dev pkg-config \
           fonts-dejavu-core poppler-utils
BUILD   ?= build
OPT     ?= -O2 -g
CFLAGS  += -std=c11 -Wall -Wextra $(OPT) -D_POSIX_C_SOURCE=200809L -Isrc
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
PKG_LIBS   = $(shell pkg-config --libs $(PKGS) 2>/dev/null)
LDLIBS  += $(PKG_LIBS) -lm -lpthread

LIB_SRC  := $(sort $(wildcard src/*.c))
CLI_SRC  := $(sort $(wildcard src/cli/*.c))
TEST_SRC := $(sort $(wildcard tests/*.c))
BENCH_SRC:= $(sort $(wildcard bench/*.c))
LIB_OBJ  := $(LIB_SRC:%.c=$(BUILD)/%.o)
CLI_OBJ  := $(CLI_SRC:%.c=$(BUILD)/%.o)
TEST_OBJ := $(TEST_SRC:%.c=$(BUILD)/%.o)
BENCH_OBJ:= $(BENCH_SRC:%.c=$(BUILD)/%.o)
BIN      ?= cushion

.PHONY: all run test sanitize bench deps clean fuzz fuzz-build
all: $(BIN)

$(BUILD)/%.o: %.c $(wildcard src/*.h src/cli/*.h tests/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(PKG_CFLAGS) -c $< -o $@

$(BUILD)/libcushion.a: $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BIN): $(CLI_OBJ) $(BUILD)/libcushion.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDFLAGS) $(LDLIBS)

$(BUILD)/run-tests: $(TEST_OBJ) $(BUILD)/libcushion.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDFLAGS) $(LDLIBS)

$(BUILD)/run-bench: $(BENCH_OBJ) $(BUILD)/libcushion.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDFLAGS) $(LDLIBS)

# Installs only what is missing; does nothing when every package is present (CI machines).
deps:
	@missing=""; for p in $(DEBS); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  SUDO=""; [ "$$(id -u)" -ne 0 ] && SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

# A FAIL or INCONCLUSIVE verdict (exit 1) is a result, not a broken run; 2 and 3 are errors.
run: deps
	$(MAKE) $(BIN)
	./$(BIN) certify cases/sp16/certify.yaml --jobs 2 --pdf || [ $$? -eq 1 ]

test: $(BIN) $(BUILD)/run-tests
	CUSHION_BIN=./$(BIN) ./$(BUILD)/run-tests

# fontconfig (loaded by pango) keeps its caches until exit: tests/lsan.supp names those reports.
sanitize:
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	$(MAKE) BUILD=build-san BIN=build-san/cushion OPT="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
	  LDFLAGS="-fsanitize=address,undefined" test

bench: $(BIN) $(BUILD)/run-bench
	CUSHION_BIN=./$(BIN) ./$(BUILD)/run-bench

# One libFuzzer binary per loader (tests/fuzz/fuzz_target.c -DCU_FUZZ_<NAME>), the library built
# with clang under ASan/UBSan into build-fuzz/; seeds are the bundled files of each kind.
FUZZ_SECONDS ?= 60
FUZZ_CC      ?= clang
FUZZ_FLAGS   := -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
FUZZ_TARGETS := yaml scene cushion case standard adapt_case adapt_table validation csv json
seeds_yaml        := $(wildcard cases/*/*.yaml standards/*.yaml templates/*.yaml tests/extreme/*.yaml tests/data/regress/*.yaml)
seeds_scene       := $(wildcard cases/sp16/*-16m.yaml tests/extreme/*.yaml)
seeds_cushion     := $(wildcard cases/*/cushion*.yaml)
seeds_case        := $(wildcard cases/*/certify.yaml)
seeds_standard    := $(wildcard standards/*.yaml)
seeds_adapt_case  := $(wildcard cases/*/adapt*.yaml)
seeds_adapt_table := $(wildcard out/*/adaptation.yaml)
seeds_validation  := $(wildcard cases/demonstrator/validation.yaml)
seeds_csv         := $(wildcard cases/demonstrator/droptests/*.csv tests/data/*.csv tests/data/regress/*.csv)
seeds_json        := $(wildcard out/*/results.json out/*/adaptation.json)

fuzz-build:
	$(MAKE) BUILD=build-fuzz CC=$(FUZZ_CC) OPT="$(FUZZ_FLAGS) -fsanitize=fuzzer-no-link" build-fuzz/libcushion.a
	@for t in $(FUZZ_TARGETS); do \
	  T=$$(echo $$t | tr a-z A-Z); \
	  echo "fuzz target $$t"; \
	  $(FUZZ_CC) -std=c11 -Wall -Wextra $(FUZZ_FLAGS) -fsanitize=fuzzer -D_POSIX_C_SOURCE=200809L -Isrc $(PKG_CFLAGS) \
	    -DCU_FUZZ_$$T tests/fuzz/fuzz_target.c build-fuzz/libcushion.a -o build-fuzz/fuzz-$$t $(LDLIBS) || exit 1; \
	done

# Each target runs FUZZ_SECONDS on a corpus seeded from the bundled files; a crash stops the run
# and leaves its reproducer as build-fuzz/crash-* (add it to tests/data/regress/).
fuzz: fuzz-build
	@for t in $(FUZZ_TARGETS); do \
	  mkdir -p build-fuzz/corpus-$$t; \
	  case $$t in \
	    yaml) s="$(seeds_yaml)";; scene) s="$(seeds_scene)";; cushion) s="$(seeds_cushion)";; \
	    case) s="$(seeds_case)";; standard) s="$(seeds_standard)";; adapt_case) s="$(seeds_adapt_case)";; \
	    adapt_table) s="$(seeds_adapt_table)";; validation) s="$(seeds_validation)";; \
	    csv) s="$(seeds_csv)";; json) s="$(seeds_json)";; \
	  esac; \
	  for f in $$s; do cp "$$f" build-fuzz/corpus-$$t/ 2>/dev/null; done; \
	  echo "== fuzz $$t for $(FUZZ_SECONDS) s"; \
	  ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	    ./build-fuzz/fuzz-$$t -max_total_time=$(FUZZ_SECONDS) -max_len=262144 -timeout=10 -rss_limit_mb=2048 \
	      -artifact_prefix=build-fuzz/ build-fuzz/corpus-$$t || exit 1; \
	done

clean:
	rm -rf build build-san build-fuzz $(BIN)
