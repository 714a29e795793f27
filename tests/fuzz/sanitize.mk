# sanitize.mk - the whole test suite under AddressSanitizer + UBSan, and the
# libFuzzer harnesses of the input parsers (tests/fuzz/).
#
#   make sanitize   rebuild everything with clang -fsanitize=address,undefined
#                   -fno-sanitize-recover=all into build/san/ (build/ is left
#                   alone) and run `make test` against it (tests/fuzz/sanitize.sh)
#   make fuzz       run each harness to FUZZ_RUNS (1000000) executions, one
#                   at a time (at most FUZZ_SECONDS, 1800, each: a pass cut
#                   short of its runs fails), on the seed corpus
#                   tests/fuzz/corpus/NAME/ (new inputs go to
#                   build/fuzz/corpus/NAME/, crashes to build/fuzz/). The
#                   logger's two harnesses run twice: FUZZ_RUNS inputs of at
#                   most FUZZ_LOGGER_SHORT (4096) samples (within
#                   FUZZ_LOGGER_SECONDS, 5400: 900 executions a second idle,
#                   fewer as its inputs grow and under load), then
#                   FUZZ_LOGGER_RUNS (10000) of up to 50000 (several events,
#                   the store's ring wrapping). tests/fuzz/fuzz_run.sh is one pass.
#
# The sanitized tree is built by the ordinary rules: the Makefile runs in a
# shadow root (build/san-root/: symlinks to the sources, build -> build/san),
# so every test script's build/... path points at the sanitized binaries
# without a change to the scripts. The fuzz harnesses link a third build,
# instrumented for coverage (build/fuzz/64; the logger's, build/fuzz/lg{64,32}).

SAN_CC    ?= clang
SAN_FLAGS := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
FUZZ_FLAGS := $(SAN_FLAGS) -fsanitize=fuzzer-no-link
FUZZ_RUNS ?= 1000000
FUZZ_LOGGER_RUNS ?= 10000
FUZZ_LOGGER_SHORT ?= 4096
FUZZ_LOGGER_SECONDS ?= 5400
FUZZ_SECONDS ?= 1800
FUZZ_NAMES := $(patsubst tests/fuzz/fuzz_%.c,%,$(filter-out tests/fuzz/fuzz_main.c,$(wildcard tests/fuzz/fuzz_*.c)))
# every harness on the double build; the logger also on the float build (the target's arithmetic)
FUZZ_BINS  := $(foreach f,$(FUZZ_NAMES),$(BUILD)/fuzz/fuzz_$(f)) $(BUILD)/fuzz/fuzz_logger_f32

.PHONY: sanitize fuzz fuzz-build fuzz-cc
sanitize:
	@CC_SAN='$(SAN_CC)' SAN_FLAGS='$(SAN_FLAGS)' sh tests/fuzz/sanitize.sh

# Inside the sanitized build the benchmark driver of tests/firmware/core_o1_test.sh
# stays as in build/: valgrind cannot run an ASan binary, and the test counts
# instructions inside core_step, which clang inlines away.
ifeq ($(SANITIZE),1)
$(BUILD)/bench/core_bench: override CFLAGS := -O2 -g
$(BUILD)/bench/core_bench: override CC := cc
endif

fuzz-cc:
	@command -v $(SAN_CC) >/dev/null || { echo "fuzz: $(SAN_CC) not installed (apt-get install -y --no-install-recommends clang libclang-rt-14-dev)"; exit 1; }

# The parsers' harnesses link a coverage-instrumented build of the library (the float
# logger needs only the core and the HAL: fuzz_logger_f32).
FUZZ_SRC64 := $(FW_SRC) $(HOST_SRC)
FUZZ_SRC32 := $(FW_SRC) $(wildcard hal/*.c hal/host/*.c)
FUZZ_CFLAGS = $(FUZZ_FLAGS) $(filter-out -MMD -MP,$(BASEFLAGS)) $(HOST_INC) -MMD -MP
$(BUILD)/fuzz/64/%.o: %.c | fuzz-cc
	@mkdir -p $(@D)
	$(SAN_CC) $(FUZZ_CFLAGS) -DCS_REAL_DOUBLE -c $< -o $@
$(BUILD)/fuzz/lib64.a: $(patsubst %.c,$(BUILD)/fuzz/64/%.o,$(FUZZ_SRC64))
	@rm -f $@; $(AR) rcs $@ $^

# The logger's harnesses drive thousands of ticks per input, and comparison
# tracing (trace-cmp, which finds the parsers' keywords) takes two thirds of
# their time: they are built without it, at -O2, and reach their million
# executions in a run of minutes.
FUZZ_LG_CFLAGS = $(filter-out -O1,$(FUZZ_CFLAGS)) -O2 -fno-sanitize-coverage=trace-cmp
$(BUILD)/fuzz/lg64/%.o: %.c | fuzz-cc
	@mkdir -p $(@D)
	$(SAN_CC) $(FUZZ_LG_CFLAGS) -DCS_REAL_DOUBLE -c $< -o $@
$(BUILD)/fuzz/lg32/%.o: %.c | fuzz-cc
	@mkdir -p $(@D)
	$(SAN_CC) $(FUZZ_LG_CFLAGS) -c $< -o $@
$(BUILD)/fuzz/liblg64.a: $(patsubst %.c,$(BUILD)/fuzz/lg64/%.o,$(FUZZ_SRC64))
	@rm -f $@; $(AR) rcs $@ $^
$(BUILD)/fuzz/liblg32.a: $(patsubst %.c,$(BUILD)/fuzz/lg32/%.o,$(FUZZ_SRC32))
	@rm -f $@; $(AR) rcs $@ $^
$(BUILD)/fuzz/fuzz_logger_f32: $(BUILD)/fuzz/lg32/tests/fuzz/fuzz_logger.o $(BUILD)/fuzz/liblg32.a
	$(SAN_CC) $(SAN_FLAGS) -fsanitize=fuzzer -o $@ $^ -lm
$(BUILD)/fuzz/fuzz_logger: $(BUILD)/fuzz/lg64/tests/fuzz/fuzz_logger.o $(BUILD)/fuzz/liblg64.a
	$(SAN_CC) $(SAN_FLAGS) -fsanitize=fuzzer -o $@ $^ -lm
$(BUILD)/fuzz/fuzz_%: $(BUILD)/fuzz/64/tests/fuzz/fuzz_%.o $(BUILD)/fuzz/lib64.a
	$(SAN_CC) $(SAN_FLAGS) -fsanitize=fuzzer -o $@ $^ -lm

fuzz-build: $(FUZZ_BINS)

fuzz: fuzz-build
	@bad=0; for f in $(FUZZ_BINS); do \
	    case $$f in \
	    *fuzz_logger*) \
	        sh tests/fuzz/fuzz_run.sh $$f $(FUZZ_RUNS) $(FUZZ_LOGGER_SECONDS) short FZ_MAX_SAMPLES=$(FUZZ_LOGGER_SHORT) || bad=$$((bad + 1)); \
	        sh tests/fuzz/fuzz_run.sh $$f $(FUZZ_LOGGER_RUNS) $(FUZZ_SECONDS) long || bad=$$((bad + 1)) ;; \
	    *) sh tests/fuzz/fuzz_run.sh $$f $(FUZZ_RUNS) $(FUZZ_SECONDS) || bad=$$((bad + 1)) ;; \
	    esac; \
	done; \
	if [ $$bad -ne 0 ]; then echo "fuzz: $$bad pass(es) found a failure or fell short (inputs in $(BUILD)/fuzz/)"; exit 1; fi; \
	echo "fuzz: every harness ran its executions without a finding"

# The same harnesses without libFuzzer, for `make test` (tests/fuzz/fuzz_test.sh):
# tests/fuzz/fuzz_main.c replays the committed corpus and a bounded number of
# deterministic mutations of it, on the ordinary build (and, under make
# sanitize, on the sanitized one).
FUZZ_REPLAY := $(foreach f,$(FUZZ_NAMES),$(BUILD)/fuzz-replay/fuzz_$(f)) $(BUILD)/fuzz-replay/fuzz_logger_f32
$(BUILD)/fuzz-replay/fuzz_%_f32: $(BUILD)/32/tests/fuzz/fuzz_%.o $(BUILD)/32/tests/fuzz/fuzz_main.o $(LIB32)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)
$(BUILD)/fuzz-replay/fuzz_%: $(BUILD)/64/tests/fuzz/fuzz_%.o $(BUILD)/64/tests/fuzz/fuzz_main.o $(LIB64)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)
all: $(FUZZ_REPLAY)

-include $(wildcard $(BUILD)/fuzz/*/*/*/*.d)
