# orbital: build, test and benchmark.  GNU make.
#   make            build build/orbital
#   make run        install what is missing, build, run the main job
#   make check      install what is missing, build, run every test
#   make check SANITIZE=1   the same under ASan + UBSan (in build-san/)
#   make bench      benchmarks (not tests)
#   VERBOSE=1       show the full command lines

ifeq ($(SANITIZE),1)
BUILD    ?= build-san
# GCC 12 gives false -Wstringop-overflow/-overread warnings on FLINT's
# one-element array types when sanitizing; they are not errors.
SANFLAGS := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined \
            -Wno-stringop-overflow -Wno-stringop-overread
export LSAN_OPTIONS := suppressions=$(CURDIR)/scripts/lsan.supp
export UBSAN_OPTIONS := print_stacktrace=1
else
BUILD    ?= build
SANFLAGS :=
endif

CC       ?= cc
CXX      ?= g++
OPT      ?= -O2 -g
WARN     := -Wall -Wextra
CPPFLAGS += -Iinclude -Isymbolic -Isrc -Iverify
CFLAGS   += -std=c99 -D_POSIX_C_SOURCE=200809L -pthread $(OPT) $(WARN) $(SANFLAGS) -MMD -MP
CXXFLAGS += -std=c++17 $(OPT) $(WARN) $(SANFLAGS) -MMD -MP \
            $(shell pkg-config --cflags ginac 2>/dev/null)
LDLIBS   += $(shell pkg-config --libs ginac 2>/dev/null) -lflint-arb -lflint \
            -lmpfr -lgmp -lstdc++ -lm
LDFLAGS  += -pthread $(SANFLAGS)

ifeq ($(VERBOSE),1)
Q :=
else
Q := @
endif

LIB_C    := $(filter-out src/main.c,$(wildcard src/*.c)) $(wildcard verify/*.c)
LIB_CXX  := $(wildcard symbolic/*.cpp)
LIB_OBJ  := $(LIB_C:%.c=$(BUILD)/%.o) $(LIB_CXX:%.cpp=$(BUILD)/%.o)
LIB      := $(BUILD)/liborbital.a
TOOL     := $(BUILD)/orbital
TEST_SRC := $(wildcard tests/t-*.c)
TESTS    := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
BENCH_SRC:= $(wildcard bench/b-*.c)
BENCHES  := $(BENCH_SRC:bench/%.c=$(BUILD)/bench/%)

.SECONDARY:
.PHONY: all run check check-unit check-pipeline bench deps clean
all: $(TOOL)

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(CPPFLAGS) $(CFLAGS) -c $< -o $@

$(BUILD)/%.o: %.cpp
	@mkdir -p $(dir $@)
	@$(if $(Q),echo "  CXX     $<")
	$(Q)$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@

$(LIB): $(LIB_OBJ)
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && ar rcs $@ $^

$(TOOL): $(BUILD)/src/main.o $(LIB)
	@$(if $(Q),echo "  LINK    $@")
	$(Q)$(CC) $(LDFLAGS) $^ $(LDLIBS) -o $@

$(BUILD)/tests/%: $(BUILD)/tests/%.o $(LIB)
	@$(if $(Q),echo "  LINK    $@")
	$(Q)$(CC) $(LDFLAGS) $^ $(LDLIBS) -o $@

$(BUILD)/bench/%: $(BUILD)/bench/%.o $(LIB)
	@$(if $(Q),echo "  LINK    $@")
	$(Q)$(CC) $(LDFLAGS) $^ $(LDLIBS) -o $@

deps:
	$(Q)sh scripts/install-deps.sh

run: deps
	$(Q)$(MAKE) --no-print-directory $(TOOL)
	$(Q)$(TOOL) run

check: deps
	$(Q)$(MAKE) --no-print-directory $(TOOL) $(TESTS)
	$(Q)$(MAKE) --no-print-directory check-unit check-pipeline

check-unit: $(TESTS)
	$(Q)sh scripts/run-tests.sh $(TESTS)

check-pipeline: $(TOOL)
	$(Q)BUILD=$(BUILD) sh tests/pipeline.sh $(TOOL)

bench: deps
	$(Q)$(MAKE) --no-print-directory $(TOOL) $(BENCHES)
	$(Q)sh bench/run.sh $(BUILD)

clean:
	rm -rf build build-san out

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
