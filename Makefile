# Cushion -- build, test, run.  See README.md.
#
#   make           build ./cushion
#   make run       install missing Debian packages, build, run the main job on the bundled example
#   make test      build and run the test suite (last line: "N passed, N failed")
#   make sanitize  the whole suite under AddressSanitizer + UndefinedBehaviorSanitizer
#   make check-layers  includes point down the layers of src/LAYERS (run by make test)
#   make bench     benchmark figures (never asserted by tests)
#   make install   the program, man page, data, completion, library, header and cushion.pc
#                  under $(DESTDIR)$(PREFIX) (PREFIX default /usr/local); make uninstall
#   make fuzz      libFuzzer on every input loader, FUZZ_SECONDS each (clang; tests/fuzz/README)

CC      ?= cc
PKGS    := gsl nlopt cairo pangocairo fontconfig yaml-0.1
DEBS    := libgsl-dev libnlopt-dev libcairo2-dev libpango1.0-dev libyaml-dev pkg-config \
           fonts-dejavu-core poppler-utils
BUILD   ?= build
OPT     ?= -O2 -g
# One folder per layer of the library (src/LAYERS); headers are included by name alone
# (#include "model.h"), so every layer folder is on the include path.  src/ itself holds the
# public header cushion.h (and, until moved into its layer, a file added flat: it still builds).
LAYER_DIRS := $(filter-out src/cli,$(patsubst %/,%,$(sort $(dir $(wildcard src/*/*.c src/*/*.h)))))
LAYER_INC  := -Isrc $(addprefix -I,$(LAYER_DIRS))
CFLAGS  += -std=c11 -Wall -Wextra $(OPT) -D_POSIX_C_SOURCE=200809L $(LAYER_INC)
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
PKG_LIBS   = $(shell pkg-config --libs $(PKGS) 2>/dev/null)
LDLIBS  += $(PKG_LIBS) -lm -lpthread

LIB_SRC  := $(sort $(wildcard src/*.c $(addsuffix /*.c,$(LAYER_DIRS))))
CLI_SRC  := $(sort $(wildcard src/cli/*.c))
TEST_SRC := $(sort $(wildcard tests/*.c))
BENCH_SRC:= $(sort $(wildcard bench/*.c))
LIB_OBJ  := $(LIB_SRC:%.c=$(BUILD)/%.o)
CLI_OBJ  := $(CLI_SRC:%.c=$(BUILD)/%.o)
TEST_OBJ := $(TEST_SRC:%.c=$(BUILD)/%.o)
BENCH_OBJ:= $(BENCH_SRC:%.c=$(BUILD)/%.o)
BIN      ?= cushion

# Installation directories (GNU names; override any of them on the command line).
PREFIX     ?= /usr/local
BINDIR     ?= $(PREFIX)/bin
LIBDIR     ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
DATADIR    ?= $(PREFIX)/share/cushion
MANDIR     ?= $(PREFIX)/share/man
DOCDIR     ?= $(PREFIX)/share/doc/cushion
BASHCOMPDIR?= $(PREFIX)/share/bash-completion/completions
VERSION    := $(shell sed -n 's/^\#define CU_VERSION "\(.*\)"/\1/p' src/base/version.h)
INSTALL    ?= install

.PHONY: all run test sanitize bench deps clean install uninstall FORCE fuzz fuzz-build check-layers
all: $(BIN)

$(BUILD)/%.o: %.c $(wildcard src/*.h src/*/*.h tests/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(PKG_CFLAGS) -c $< -o $@

# The installed share directory is compiled into datapath.o (the last step of the data search path,
# src/io/datapath.h); the stamp changes only when DATADIR does, so a new PREFIX rebuilds that object.
$(BUILD)/datadir.stamp: FORCE
	@mkdir -p $(dir $@)
	@echo '$(DATADIR)' | cmp -s - $@ || echo '$(DATADIR)' > $@
$(BUILD)/src/io/datapath.o: $(BUILD)/datadir.stamp
$(BUILD)/src/io/datapath.o: CFLAGS += -DCU_DATADIR='"$(DATADIR)"'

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
	./$(BIN) certify cases/sp16/certify-uncertainty.yaml --jobs 2 --pdf || [ $$? -eq 1 ]

# CUSHION_BUILD, CUSHION_CC and CUSHION_LDFLAGS let tests/test_install.c install this very build
# (make install BUILD=... BIN=...) and link the example program the way the library was built.
test: check-layers $(BIN) $(BUILD)/run-tests
	CUSHION_BIN=./$(BIN) CUSHION_BUILD=$(BUILD) CUSHION_CC='$(CC)' CUSHION_LDFLAGS='$(LDFLAGS)' ./$(BUILD)/run-tests

# The include rule of the layers (src/LAYERS, docs/design.md): fails, naming file:line, on an
# include of a higher layer, an include cycle inside a layer, or a file in no layer's folder.
# tests/test_layers.c runs the same program on planted trees.
$(BUILD)/check-layers: tools/check_layers.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -o $@ $< $(LDFLAGS)

check-layers: $(BUILD)/check-layers
	./$(BUILD)/check-layers src

# fontconfig (loaded by pango) keeps its caches until exit: tests/lsan.supp names those reports.
sanitize:
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	$(MAKE) BUILD=build-san BIN=build-san/cushion OPT="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
	  LDFLAGS="-fsanitize=address,undefined" test

# The scipy peer (issue 14) runs where some python3 has scipy (Debian: python3-scipy); it reads
# the work-precision data run-bench leaves in $(BUILD)/bench-ours.txt.
bench: $(BIN) $(BUILD)/run-bench
	CUSHION_BIN=./$(BIN) CUSHION_BENCH_OURS=$(BUILD)/bench-ours.txt ./$(BUILD)/run-bench
	@py=""; for p in python3 /usr/bin/python3; do $$p -c 'import scipy' >/dev/null 2>&1 && { py=$$p; break; }; done; \
	echo; echo "== scipy peer: the same equations with scipy solve_ivp (bench/scipy_peer.py)"; \
	if [ -n "$$py" ]; then $$py bench/scipy_peer.py $(BUILD)/bench-ours.txt; \
	else echo "  skipped: no python3 with scipy (Debian: apt-get install python3-scipy)"; fi

# ---- installation -------------------------------------------------------------------------
# The bundled cases go to $(DATADIR)/cases next to standards/ and templates/, so their relative
# `standard: ../../standards/...` keeps pointing at the installed standards.
HEADERS  := $(sort $(wildcard src/*.h $(addsuffix /*.h,$(LAYER_DIRS))))
DATA_DIRS:= $(wildcard standards templates schemas)
EXAMPLES := $(wildcard docs/examples/*.c docs/examples/Makefile)
CASE_FILES := $(sort $(wildcard cases/*/*.yaml cases/*/droptests/*))

$(BUILD)/cushion.pc: cushion.pc.in src/base/version.h FORCE
	@mkdir -p $(dir $@)
	@sed -e 's|@PREFIX@|$(PREFIX)|g' \
	     -e "s|@INCLUDE_FROM_PC@|$$(realpath -m --relative-to='$(LIBDIR)/pkgconfig' '$(INCLUDEDIR)')|g" \
	     -e 's|@DATADIR@|$(DATADIR)|g' -e 's|@VERSION@|$(VERSION)|g' -e 's|@REQUIRES@|$(PKGS)|g' cushion.pc.in > $@.tmp
	@cmp -s $@.tmp $@ && rm -f $@.tmp || mv $@.tmp $@

install: $(BIN) $(BUILD)/libcushion.a $(BUILD)/cushion.pc
	$(INSTALL) -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(BASHCOMPDIR) \
	  $(DESTDIR)$(LIBDIR)/pkgconfig $(DESTDIR)$(INCLUDEDIR)/cushion $(DESTDIR)$(DOCDIR)/examples
	$(INSTALL) -m 755 $(BIN) $(DESTDIR)$(BINDIR)/cushion
	sed 's|/usr/local/|$(PREFIX)/|g' man/cushion.1 > $(DESTDIR)$(MANDIR)/man1/cushion.1   # the page's FILES
	chmod 644 $(DESTDIR)$(MANDIR)/man1/cushion.1
	$(INSTALL) -m 644 completion/cushion.bash $(DESTDIR)$(BASHCOMPDIR)/cushion
	$(INSTALL) -m 644 $(BUILD)/libcushion.a $(DESTDIR)$(LIBDIR)/libcushion.a
	$(INSTALL) -m 644 $(HEADERS) $(DESTDIR)$(INCLUDEDIR)/cushion/
	$(INSTALL) -m 644 $(BUILD)/cushion.pc $(DESTDIR)$(LIBDIR)/pkgconfig/cushion.pc
	$(if $(EXAMPLES),$(INSTALL) -m 644 $(EXAMPLES) $(DESTDIR)$(DOCDIR)/examples/)
	for d in $(DATA_DIRS); do \
	  $(INSTALL) -d $(DESTDIR)$(DATADIR)/$$d && $(INSTALL) -m 644 $$d/* $(DESTDIR)$(DATADIR)/$$d/ || exit 1; \
	done
	for f in $(CASE_FILES); do \
	  $(INSTALL) -d $(DESTDIR)$(DATADIR)/$$(dirname $$f) && $(INSTALL) -m 644 $$f $(DESTDIR)$(DATADIR)/$$f || exit 1; \
	done

# Removes what install put there, and the directories that are cushion's own.
uninstall:
	rm -f $(DESTDIR)$(BINDIR)/cushion $(DESTDIR)$(MANDIR)/man1/cushion.1 $(DESTDIR)$(BASHCOMPDIR)/cushion \
	  $(DESTDIR)$(LIBDIR)/libcushion.a $(DESTDIR)$(LIBDIR)/pkgconfig/cushion.pc
	rm -rf $(DESTDIR)$(INCLUDEDIR)/cushion $(DESTDIR)$(DATADIR) $(DESTDIR)$(DOCDIR)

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
	  $(FUZZ_CC) -std=c11 -Wall -Wextra $(FUZZ_FLAGS) -fsanitize=fuzzer -D_POSIX_C_SOURCE=200809L $(LAYER_INC) $(PKG_CFLAGS) \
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
