# Fuzzing (issue 10), included by the Makefile: make fuzz builds the
# libFuzzer harnesses of tests/fuzz with clang into obj-fuzz and runs each
# for FUZZTIME seconds from its seed corpus in tests/fuzz/corpus (new
# inputs go to obj-fuzz/corpus, findings to obj-fuzz/artifacts, logs to
# obj-fuzz/*.log), then with FUZZREPLAY=1 replays the corpus with a leak
# check of every input.  make fuzz-clean removes obj-fuzz.
FUZZCC    = clang
FUZZTIME  = 60
FUZZREPLAY = 1
FB        = obj-fuzz
FUZZSAN   = -fsanitize=address,undefined -fno-sanitize-recover=all
FUZZFLAGS = $(CPPFLAGS) -Ilib -I$(FB)/gen -std=c11 -O1 -g \
            -fno-omit-frame-pointer -Wall -Wextra -Wshadow -pedantic
FUZZLIBS  = fuzz_num fuzz_rec fuzz_model
FUZZPROGS = $(PROGS:%=fuzz_%)
FUZZERS   = $(FUZZLIBS:%=$(FB)/fuzz/%) $(FUZZPROGS:%=$(FB)/fuzz/%)

fuzz-build:
	@$(MAKE) -s B=$(FB) OPT='-O1 -fno-omit-frame-pointer' \
		CC='$(FUZZCC) -fsanitize=fuzzer-no-link $(FUZZSAN)' $(FB)/liberkit.a
	@$(MAKE) -s $(FUZZERS)

$(FUZZLIBS:%=$(FB)/fuzz/%): $(FB)/fuzz/%: tests/fuzz/%.c $(FB)/liberkit.a lib/*.h
	@mkdir -p $(@D)
	$(FUZZCC) -fsanitize=fuzzer $(FUZZSAN) $(FUZZFLAGS) -o $@ $< \
		$(FB)/liberkit.a $(LDLIBS)

# a program's main runs in a child per input (see tests/fuzz/fuzz_prog.c)
$(FB)/fuzz/cntrs.o: tests/fuzz/cntrs.c
	@mkdir -p $(@D)
	$(FUZZCC) $(FUZZSAN) $(FUZZFLAGS) -c -o $@ tests/fuzz/cntrs.c

$(FUZZPROGS:%=$(FB)/fuzz/%): $(FB)/fuzz/fuzz_%: tests/fuzz/fuzz_prog.c cmd/%.c \
		$(FB)/fuzz/cntrs.o $(FB)/liberkit.a lib/*.h
	@mkdir -p $(@D)
	$(FUZZCC) -fsanitize=fuzzer $(FUZZSAN) $(FUZZFLAGS) -Dmain=erkit_main \
		-DFUZZ_PROG='"$*"' -DFUZZ_MODEL=$(if $(filter erpredict,$*),1,0) \
		-Wl,--wrap=exit -o $@ tests/fuzz/fuzz_prog.c cmd/$*.c \
		$(FB)/fuzz/cntrs.o $(FB)/liberkit.a $(LDLIBS)

fuzz: fuzz-build
	@mkdir -p $(FB)/artifacts
	@for f in $(FUZZLIBS) $(FUZZPROGS); do \
		mkdir -p $(FB)/corpus/$$f; \
		$(FB)/fuzz/$$f -max_total_time=$(FUZZTIME) -max_len=16384 \
			-rss_limit_mb=0 -malloc_limit_mb=2048 \
			-timeout=25 -artifact_prefix=$(FB)/artifacts/$$f- \
			$(FB)/corpus/$$f tests/fuzz/corpus/$$f >$(FB)/$$f.log 2>&1 || \
			{ tail -60 $(FB)/$$f.log; echo "fuzz $$f: FOUND (see" \
			"$(FB)/$$f.log, $(FB)/artifacts)"; exit 1; }; \
		if [ "$(FUZZREPLAY)" = 1 ]; then \
			ERKIT_FUZZ_LEAKS=1 $(FB)/fuzz/$$f -runs=0 -rss_limit_mb=0 \
			-artifact_prefix=$(FB)/artifacts/$$f- $(FB)/corpus/$$f \
			>$(FB)/$$f-replay.log 2>&1 || { tail -60 \
			$(FB)/$$f-replay.log; echo "fuzz $$f: FOUND in the" \
			"replay"; exit 1; }; fi; \
		echo "fuzz $$f: $(FUZZTIME) s, no findings; corpus" \
			"$$(ls $(FB)/corpus/$$f | wc -l) inputs"; \
	done

fuzz-clean:
	rm -rf $(FB)

.PHONY: fuzz fuzz-build fuzz-clean
