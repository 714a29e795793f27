# crashsim - build, test, run. `make` builds the host tools; `make test` runs
# everything (unit tests, CLI tests, the emulated firmware); `make run` replays
# the shipped NHTSA recording through the firmware core; `make install
# PREFIX=DIR` installs the tools and the man page.
#
# The firmware core (firmware/*.c) is built twice from the same sources:
#   build/64  double  (-DCS_REAL_DOUBLE)  host analysis: build/crashsim
#   build/32  float   (as on the logger)  build/crashsim-f32, bit-identical to
#                                         the Cortex-M4F image (see linker/target.mk)
# Source files are found by wildcard: a new module needs no Makefile edit.
# Per-area rules live in */*.mk (target image, proof, benchmarks).

CC      ?= cc
BUILD   := build
HOST_RATE := 50000
WARN    := -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes
CFLAGS  ?= -O2 -g
# The include path is the dependency rule: the core sees only itself and the
# HAL contract; the HAL its ports and the core; host code names the folder of
# every host header ("models/model.h").
FW_INC   := -Ifirmware -Ihal
HOST_INC := $(FW_INC) -Ihost_sim
BASEFLAGS := -std=c11 $(WARN) -ffp-contract=off -fno-math-errno -MMD -MP \
             -D_DEFAULT_SOURCE -DCS_MAX_RATE_HZ=$(HOST_RATE)
FWFLAGS := -ffreestanding $(FW_INC)
LDLIBS  := -lm

FW_SRC   := $(wildcard firmware/*.c)
HOST_SRC := $(filter-out host_sim/crashsim.c,$(wildcard host_sim/*/*.c host_sim/*/*/*.c)) $(wildcard hal/host/*.c) $(wildcard hal/*.c)
TEST_SRC := $(wildcard tests/*/test_*.c)

obj = $(patsubst %.c,$(BUILD)/$(1)/%.o,$(2))
# tests also see their shared harness (tests/check.h)
$(BUILD)/64/tests/%.o $(BUILD)/32/tests/%.o: HOST_INC += -Itests

LIB64 := $(BUILD)/libcs64.a
LIB32 := $(BUILD)/libcs32.a
TESTS := $(patsubst tests/%.c,$(BUILD)/tests/%,$(TEST_SRC))

.PHONY: all test run bench clean install
all: $(BUILD)/crashsim $(BUILD)/crashsim-f32 $(BUILD)/crashsim.1 $(TESTS)

$(BUILD)/64/firmware/%.o: firmware/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(BASEFLAGS) $(FWFLAGS) -DCS_REAL_DOUBLE -c $< -o $@
$(BUILD)/32/firmware/%.o: firmware/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(BASEFLAGS) $(FWFLAGS) -c $< -o $@
$(BUILD)/64/%.o: %.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(BASEFLAGS) $(HOST_INC) -DCS_REAL_DOUBLE -c $< -o $@
$(BUILD)/32/%.o: %.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(BASEFLAGS) $(HOST_INC) -c $< -o $@

$(LIB64): $(call obj,64,$(FW_SRC) $(HOST_SRC))
	@rm -f $@; $(AR) rcs $@ $^
$(LIB32): $(call obj,32,$(FW_SRC) $(HOST_SRC))
	@rm -f $@; $(AR) rcs $@ $^

$(BUILD)/crashsim: $(BUILD)/64/host_sim/crashsim.o $(LIB64)
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)
$(BUILD)/crashsim-f32: $(BUILD)/32/host_sim/crashsim.o $(LIB32)
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)

# The man page, with the version from its one place (host_sim/cli/version.h).
VERSION := $(shell sed -n 's/^\#define CRASHSIM_VERSION "\(.*\)"/\1/p' host_sim/cli/version.h)
$(BUILD)/crashsim.1: host_sim/cli/crashsim.1 host_sim/cli/version.h
	@mkdir -p $(@D)
	sed 's/@VERSION@/$(VERSION)/g' $< > $@

# make install PREFIX=/opt/crashsim (default /usr/local; DESTDIR for staging)
PREFIX ?= /usr/local
install: $(BUILD)/crashsim $(BUILD)/crashsim-f32 $(BUILD)/crashsim.1
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/man/man1
	install -m 755 $(BUILD)/crashsim $(BUILD)/crashsim-f32 $(DESTDIR)$(PREFIX)/bin/
	install -m 644 $(BUILD)/crashsim.1 $(DESTDIR)$(PREFIX)/share/man/man1/

# tests/GROUP/test_NAME.c links the double core; tests/GROUP/test_NAME_f32.c the float one.
$(BUILD)/tests/%_f32: $(BUILD)/32/tests/%_f32.o $(LIB32)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)
$(BUILD)/tests/%: $(BUILD)/64/tests/%.o $(LIB64)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)

test: all
	@sh tests/run.sh

RECORDING := tests/data/nhtsa-10146/v10146.EV5
run: $(BUILD)/crashsim-f32
	$(BUILD)/crashsim-f32 replay $(RECORDING)

bench: all
	@for b in tests/bench/*.sh; do [ -e "$$b" ] && sh "$$b" || exit 1; done

clean:
	rm -rf $(BUILD)

-include $(wildcard $(BUILD)/*/*/*.d $(BUILD)/*/*/*/*.d $(BUILD)/*/*/*/*/*.d)
include $(wildcard firmware/*.mk hal/*.mk host_sim/*.mk tests/*/*.mk linker/*.mk)
