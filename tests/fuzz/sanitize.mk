# sanitize.mk - the whole test suite under AddressSanitizer + UBSan, and the
# libFuzzer harnesses of the input parsers (tests/fuzz/).
#
#   make sanitize   rebuild everything with clang -fsanitize=address,undefined
#                   -fno-sanitize-recover=all into build/san/ (build/ is left
#                   alone) and run `make test` against it (tests/fuzz/sanitize.sh)
#   make fuzz       run each parser's harness to FUZZ_RUNS (1000000)
#                   executions and the logger's to FUZZ_LOGGER_RUNS (10000:
#                   each of its inputs drives the whole logger over up to
#                   50000 samples, 20-50 executions a second), one at a time
#                   (at most FUZZ_SECONDS, 1800, each: a harness cut short of
#                   its runs fails), on the seed corpus tests/fuzz/corpus/NAME/ (new inputs go
#                   to build/fuzz/corpus/NAME/, crashes to build/fuzz/)
#
# The sanitized tree is built by the ordinary rules: the Makefile runs in a
# shadow root (build/san-root/: symlinks to the sources, build -> build/san),
# so every test script's build/... path points at the sanitized binaries
# without a change to the scripts. The fuzz harnesses link a third build,
# instrumented for coverage (build/fuzz/{64,32}).

SAN_CC    ?= clang
SAN_FLAGS := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
FUZZ_FLAGS := $(SAN_FLAGS) -fsanitize=fuzzer-no-link
FUZZ_RUNS ?= 1000000
FUZZ_LOGGER_RUNS ?= 10000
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

# The harnesses link a coverage-instrumented build of the library (the float
# one only needs the core and the HAL: fuzz_logger_f32).
FUZZ_SRC64 := $(FW_SRC) $(HOST_SRC)
FUZZ_SRC32 := $(FW_SRC) $(wildcard hal/*.c hal/host/*.c)
FUZZ_CFLAGS = $(FUZZ_FLAGS) $(filter-out -MMD -MP,$(BASEFLAGS)) $(HOST_INC) -MMD -MP
$(BUILD)/fuzz/64/%.o: %.c | fuzz-cc
	@mkdir -p $(@D)
	$(SAN_CC) $(FUZZ_CFLAGS) -DCS_REAL_DOUBLE -c $< -o $@
$(BUILD)/fuzz/32/%.o: %.c | fuzz-cc
	@mkdir -p $(@D)
	$(SAN_CC) $(FUZZ_CFLAGS) -c $< -o $@
$(BUILD)/fuzz/lib64.a: $(patsubst %.c,$(BUILD)/fuzz/64/%.o,$(FUZZ_SRC64))
	@rm -f $@; $(AR) rcs $@ $^
$(BUILD)/fuzz/lib32.a: $(patsubst %.c,$(BUILD)/fuzz/32/%.o,$(FUZZ_SRC32))
	@rm -f $@; $(AR) rcs $@ $^

$(BUILD)/fuzz/fuzz_%_f32: $(BUILD)/fuzz/32/tests/fuzz/fuzz_%.o $(BUILD)/fuzz/lib32.a
	$(SAN_CC) $(SAN_FLAGS) -fsanitize=fuzzer -o $@ $^ -lm
$(BUILD)/fuzz/fuzz_%: $(BUILD)/fuzz/64/tests/fuzz/fuzz_%.o $(BUILD)/fuzz/lib64.a
	$(SAN_CC) $(SAN_FLAGS) -fsanitize=fuzzer -o $@ $^ -lm

fuzz-build: $(FUZZ_BINS)

fuzz: fuzz-build
	@bad=0; for f in $(FUZZ_BINS); do \
	    n=$$(basename $$f); c=$$(echo $$n | sed 's/^fuzz_//; s/_f32$$//'); \
	    mkdir -p $(BUILD)/fuzz/corpus/$$n; \
	    t0=$$(date +%s); want=$(FUZZ_RUNS); case $$n in fuzz_logger*) want=$(FUZZ_LOGGER_RUNS) ;; esac; \
	    $$f -runs=$$want -max_total_time=$(FUZZ_SECONDS) -max_len=16384 -rss_limit_mb=1024 -malloc_limit_mb=512 -print_final_stats=1 \
	        -artifact_prefix=$(BUILD)/fuzz/$$n- $(BUILD)/fuzz/corpus/$$n tests/fuzz/corpus/$$c >$(BUILD)/fuzz/$$n.log 2>&1; \
	    rc=$$?; runs=$$(sed -n 's/^stat::number_of_executed_units: *//p' $(BUILD)/fuzz/$$n.log); \
	    [ "$${runs:-0}" -ge $$want ] || { echo "$$n: cut short at $${runs:-0} of $$want runs"; rc=1; }; \
	    echo "$$n: $$runs runs in $$(( $$(date +%s) - t0 )) s, $$(grep -o 'cov: [0-9]*' $(BUILD)/fuzz/$$n.log | tail -1) edges, corpus $$(ls $(BUILD)/fuzz/corpus/$$n | wc -l)"; \
	    if [ $$rc -ne 0 ]; then bad=$$((bad + 1)); grep -E "ERROR|runtime error|invariant failed|Test unit written" $(BUILD)/fuzz/$$n.log | head -5; fi; \
	done; \
	if [ $$bad -ne 0 ]; then echo "fuzz: $$bad harness(es) found a failure (inputs in $(BUILD)/fuzz/)"; exit 1; fi; \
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
