# erkit: GNU make.  make; make check; make install PREFIX=... DESTDIR=...
.SUFFIXES:

VERSION   = 0.1.0
PREFIX    = /usr/local
BINDIR    = $(PREFIX)/bin
MANPREFIX = $(PREFIX)/share/man
DESTDIR   =

CC      = cc
OPT     = -O2
CFLAGS  = -std=c11 $(OPT) -g -Wall -Wextra -Wshadow -Wstrict-prototypes \
          -Wmissing-prototypes -pedantic
CPPFLAGS = -D_POSIX_C_SOURCE=200809L -DERKIT_VERSION='"$(VERSION)"'
LDFLAGS =
LDLIBS  = -lm
# Threads: lib/chebacc.c and lib/hysfit.c call pthread_* (nm -u obj/lib/*.o),
# and liberkit.a brings in an object only where it is used, so -lpthread
# goes only to what links those two: erfit, erident and their tests.
%/bin/erfit %/bin/erident %/tests/test_cheb %/tests/test_hysteresis \
%/fuzz/fuzz_erfit %/fuzz/fuzz_erident: LDLIBS += -lpthread

# B is the build directory: obj for the normal build, obj-san for the
# sanitizer build (make check runs both).
B = obj

PROGS  = erflow erdamp ertransient erfit erpredict erident ercontrol
LIBSRC = $(filter-out lib/gen_%.c,$(wildcard lib/*.c))
LIBOBJ = $(LIBSRC:lib/%.c=$(B)/lib/%.o)
UNITSRC = $(wildcard tests/unit/test_*.c)
UNITS  = $(UNITSRC:tests/unit/%.c=$(B)/tests/%)
TOOLS  = $(B)/tests/passthru $(B)/tests/reprint
BINS   = $(PROGS:%=$(B)/bin/%)

all: $(BINS) bin-links

# bin/ holds the programs of the normal build (what README and man pages use)
bin-links: $(BINS)
	@mkdir -p bin
	@if [ "$(B)" = obj ]; then for p in $(PROGS); do \
		cmp -s $(B)/bin/$$p bin/$$p || cp -f $(B)/bin/$$p bin/$$p; \
		done; fi

$(B)/lib/%.o: lib/%.c lib/*.h
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Ilib -I$(B)/gen $(CFLAGS) $(VECOPT) -c -o $@ $<

$(B)/lib/num.o: $(B)/gen/pow5_tables.h

# The least-squares sums' hot loop (chebsums.c: axpy_dd) updates a
# record's moments independently of one another; -O3 lets the compiler do
# two or four at once.  Each is the same sequence of IEEE operations as
# before (no FMA: -std=c11 keeps contraction off), so the sums and the
# models are the same to the bit, made 1.5 times faster on x86-64.
$(B)/lib/chebsums.o: VECOPT = -O3

# num.c's 128-bit tables (powers of 5 for parsing, of 10 for printing),
# computed exactly at build time, with a check of floorlog.h.
$(B)/gen/pow5_tables.h: lib/gen_pow5.c lib/floorlog.h
	@mkdir -p $(@D)
	$(CC) -std=c11 -O1 -o $(B)/gen/gen_pow5 lib/gen_pow5.c
	$(B)/gen/gen_pow5 > $@.tmp && mv $@.tmp $@

$(B)/liberkit.a: $(LIBOBJ)
	rm -f $@
	ar rcs $@ $(LIBOBJ)

$(B)/bin/%: cmd/%.c $(B)/liberkit.a lib/*.h
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Ilib $(CFLAGS) $(LDFLAGS) -o $@ $< $(B)/liberkit.a $(LDLIBS)

$(B)/tests/%: tests/unit/%.c $(B)/liberkit.a lib/*.h tests/unit/*.h
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Ilib -Itests/unit $(CFLAGS) $(LDFLAGS) -o $@ $< $(B)/liberkit.a $(LDLIBS)

$(B)/tests/%: tests/tools/%.c $(B)/liberkit.a lib/*.h
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Ilib $(CFLAGS) $(LDFLAGS) -o $@ $< $(B)/liberkit.a $(LDLIBS)

build-tests: $(BINS) $(UNITS) $(TOOLS)

# make check runs JOBS tests at a time (the unit-test programs, the cases
# and the example scripts); the builds run -j$(JOBS) unless make was given
# its own -j.
JOBS   = 2
MAKEJ  = $(if $(filter -j%,$(MAKEFLAGS)),,-j$(JOBS))
SANCC  = $(CC) -fsanitize=address,undefined -fno-sanitize-recover=all
SANOPT = -O1 -fno-omit-frame-pointer

# Run the unit tests and the end-to-end cases against build directory B.
run-tests: build-tests
	@sh tests/run-unit.sh -j$(JOBS) $(B) $(UNITS)
	@sh tests/run.sh -j$(JOBS) $(CASEFLAGS) $(B)

# Every test, a line per stage.  The tests that read the measured records
# (../shared/data, or ERKIT_DATA=DIR) are skipped by name without them;
# ERKIT_NEED_DATA=1 makes that an error.  check-all adds the slow extras.
check:
	@echo "== check 1/6: build the programs and tests (obj), and the sanitizer build (obj-san)"
	@$(MAKE) -s $(MAKEJ) all build-tests B=obj
	@$(MAKE) -s $(MAKEJ) build-tests B=obj-san OPT='$(SANOPT)' CC='$(SANCC)'
	@MAKE='$(MAKE)' SANOPT='$(SANOPT)' SANCC='$(SANCC)' sh tests/check.sh $(JOBS)

# check, then the slow extras: the cases of tests/sanitizer-slow under the
# sanitizers, the README's slow blocks (make report), more property rounds
# under the sanitizers, every figure of the report, the flat-memory test
# at 10 million records
check-all: check
	@echo "== check-all: the slow extras"
	@sh tests/run.sh -j$(JOBS) obj-san $$(sed 's/#.*//' tests/sanitizer-slow)
	@ERKIT_CHECK_ALL=1 sh tests/examples.sh obj README
	@sh tests/property.sh obj-san 15
	@ERKIT_CHECK_ALL=1 sh scripts/check-figures.sh obj/bin
	@sh tests/rss.sh obj 10000000

bench: all $(B)/tests/reprint
	@sh scripts/bench.sh $(B)

demo: all
	@sh scripts/demo.sh

# The batch report: figures, models, predictions and metrics in report/.
report: all
	@$(MAKE) -f scripts/report.mk report

install: all install-man
	mkdir -p $(DESTDIR)$(BINDIR)
	for p in $(PROGS); do cp -f bin/$$p $(DESTDIR)$(BINDIR)/$$p; \
		chmod 755 $(DESTDIR)$(BINDIR)/$$p; done

# the pages alone (tests/man-paths.sh checks what this installs)
install-man:
	mkdir -p $(DESTDIR)$(MANPREFIX)/man1 $(DESTDIR)$(MANPREFIX)/man7
	for p in $(PROGS); do cp -f man/$$p.1 $(DESTDIR)$(MANPREFIX)/man1/$$p.1; \
		chmod 644 $(DESTDIR)$(MANPREFIX)/man1/$$p.1; done
	cp -f man/erkit.7 $(DESTDIR)$(MANPREFIX)/man7/erkit.7
	chmod 644 $(DESTDIR)$(MANPREFIX)/man7/erkit.7

uninstall:
	for p in $(PROGS); do rm -f $(DESTDIR)$(BINDIR)/$$p \
		$(DESTDIR)$(MANPREFIX)/man1/$$p.1; done
	rm -f $(DESTDIR)$(MANPREFIX)/man7/erkit.7

# The static analyser: cppcheck over lib/ and cmd/, clean on main and run
# by CI.  A finding that is not a fault is silenced where it stands, by a
# "cppcheck-suppress" comment that says why.  (gcc -fanalyzer, tried too,
# found the three faults fixed with this target, but gcc 12's analyzer
# also reports paths that cannot happen, so it is not run.)
lint: $(B)/gen/pow5_tables.h
	cppcheck -q --std=c11 --enable=warning,portability --inline-suppr \
	    --error-exitcode=1 -D_POSIX_C_SOURCE=200809L -Ilib -I$(B)/gen \
	    lib cmd

clean:
	rm -rf obj obj-san bin report demo-out

.PHONY: all bin-links build-tests run-tests check check-all bench demo report install \
	install-man lint \
	uninstall clean

# ---- Hardening (issue 10): fuzzing and the stress test -------------------
# make fuzz [FUZZTIME=s]: the libFuzzer harnesses (tests/fuzz/fuzz.mk).
# make stress runs the flat-memory test with 10 million records (make
# check runs 1 million).
include tests/fuzz/fuzz.mk

stress: all
	@sh tests/rss.sh obj 10000000

.PHONY: stress
