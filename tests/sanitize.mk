# sanitize.mk - the whole test suite under AddressSanitizer + UBSan, and the
# libFuzzer harnesses of the input parsers (tests/fuzz/).
#
#   make sanitize   rebuild everything with clang -fsanitize=address,undefined
#                   -fno-sanitize-recover=all into build/san/ (build/ is left
#                   alone) and run `make test` against it (tests/sanitize.sh)
#   make fuzz       run each harness for FUZZ_SECONDS (60) s, one at a time,
#                   on the seed corpus tests/fuzz/corpus/NAME/ (new inputs go
#                   to build/fuzz/corpus/NAME/, crashes to build/fuzz/)
#
# The sanitized tree is built by the ordinary rules: the Makefile runs in a
# shadow root (build/san-root/: symlinks to the sources, build -> build/san),
# so every test script's build/... path points at the sanitized binaries
# without a change to the scripts. The fuzz harnesses link a third build of
# the library, instrumented for coverage (build/fuzz/{64,32}).

SAN_CC    ?= clang
SAN_FLAGS := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
FUZZ_FLAGS := $(SAN_FLAGS) -fsanitize=fuzzer-no-link
FUZZ_SECONDS ?= 60
FUZZ_NAMES := $(patsubst tests/fuzz/fuzz_%.c,%,$(wildcard tests/fuzz/fuzz_*.c))
FUZZ_BINS  := $(foreach f,$(FUZZ_NAMES),$(BUILD)/fuzz/fuzz_$(f) $(BUILD)/fuzz/fuzz_$(f)_f32)

.PHONY: sanitize fuzz fuzz-build fuzz-libs
sanitize:
	@CC_SAN='$(SAN_CC)' SAN_FLAGS='$(SAN_FLAGS)' sh tests/sanitize.sh

# Inside the sanitized build the benchmark driver of tests/core_o1_test.sh
# stays as in build/: valgrind cannot run an ASan binary, and the test counts
# instructions inside core_step, which clang inlines away.
ifeq ($(SANITIZE),1)
$(BUILD)/bench/core_bench: override CFLAGS := -O2 -g
$(BUILD)/bench/core_bench: override CC := cc
endif

# The library, coverage-instrumented (the Makefile's own rules, another BUILD).
fuzz-libs:
	@$(MAKE) --no-print-directory BUILD=$(BUILD)/fuzz CC=$(SAN_CC) CFLAGS='$(FUZZ_FLAGS)' \
	    $(BUILD)/fuzz/libcs64.a $(BUILD)/fuzz/libcs32.a

$(BUILD)/fuzz/fuzz_%_f32: tests/fuzz/fuzz_%.c tests/fuzz/fuzz_util.h fuzz-libs
	$(SAN_CC) $(SAN_FLAGS) -fsanitize=fuzzer $(BASEFLAGS) -MF $@.d -o $@ $< $(BUILD)/fuzz/libcs32.a -lm
$(BUILD)/fuzz/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/fuzz_util.h fuzz-libs
	$(SAN_CC) $(SAN_FLAGS) -fsanitize=fuzzer $(BASEFLAGS) -DCS_REAL_DOUBLE -MF $@.d -o $@ $< $(BUILD)/fuzz/libcs64.a -lm

fuzz-build: $(FUZZ_BINS)

fuzz: fuzz-build
	@for f in $(FUZZ_BINS); do \
	    n=$$(basename $$f); c=$$(echo $$n | sed 's/^fuzz_//; s/_f32$$//'); \
	    mkdir -p $(BUILD)/fuzz/corpus/$$n; \
	    echo "== $$n: $(FUZZ_SECONDS) s"; \
	    $$f -max_total_time=$(FUZZ_SECONDS) -max_len=8192 -rss_limit_mb=1024 -malloc_limit_mb=512 -print_final_stats=1 \
	        -artifact_prefix=$(BUILD)/fuzz/$$n- $(BUILD)/fuzz/corpus/$$n tests/fuzz/corpus/$$c 2>$(BUILD)/fuzz/$$n.log; \
	    rc=$$?; grep -E "^(stat::number_of_executed_units|stat::new_units_added)|^#[0-9]+.*DONE" $(BUILD)/fuzz/$$n.log; \
	    [ $$rc -eq 0 ] || { echo "$$n: FAILED (exit $$rc), see $(BUILD)/fuzz/$$n.log"; tail -40 $(BUILD)/fuzz/$$n.log; exit 1; }; \
	done; echo "fuzz: all harnesses ran $(FUZZ_SECONDS) s without a finding"
