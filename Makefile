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
LDLIBS  = -lm -lpthread

# B is the build directory: obj for the normal build, obj-san for the
# sanitizer build (make check runs both).
B = obj

PROGS  = erflow erdamp ertransient erfit erpredict erident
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
	$(CC) $(CPPFLAGS) -Ilib -I$(B)/gen $(CFLAGS) -c -o $@ $<

$(B)/lib/num.o: $(B)/gen/pow5_tables.h

# Ryu's 128-bit power-of-5 tables, computed exactly at build time.
$(B)/gen/pow5_tables.h: lib/gen_pow5.c
	@mkdir -p $(@D)
	$(CC) -std=c11 -O1 -o $(B)/gen/gen_pow5 lib/gen_pow5.c
	$(B)/gen/gen_pow5 > $@.tmp && mv $@.tmp $@

$(B)/liberkit.a: $(LIBOBJ)
	rm -f $@
	ar rcs $@ $(LIBOBJ)

$(B)/bin/%: cmd/%.c $(B)/liberkit.a lib/*.h
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Ilib $(CFLAGS) $(LDFLAGS) -o $@ $< $(B)/liberkit.a $(LDLIBS)

$(B)/tests/%: tests/unit/%.c $(B)/liberkit.a lib/*.h tests/unit/check.h
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Ilib -Itests/unit $(CFLAGS) $(LDFLAGS) -o $@ $< $(B)/liberkit.a $(LDLIBS)

$(B)/tests/%: tests/tools/%.c $(B)/liberkit.a lib/*.h
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Ilib $(CFLAGS) $(LDFLAGS) -o $@ $< $(B)/liberkit.a $(LDLIBS)

build-tests: $(BINS) $(UNITS) $(TOOLS)

# Run the unit tests and the end-to-end cases against build directory B.
run-tests: build-tests
	@sh tests/run-unit.sh $(B) $(UNITS)
	@sh tests/run.sh $(B)

check: all
	@$(MAKE) -s run-tests B=obj
	@$(MAKE) -s run-tests B=obj-san OPT='-O1 -fno-omit-frame-pointer' \
		CFLAGS_SAN=1 CC='$(CC) -fsanitize=address,undefined -fno-sanitize-recover=all'
	@sh tests/lint-man.sh
	@sh scripts/check-figures.sh obj/bin

bench: all $(B)/tests/reprint
	@sh scripts/bench.sh $(B)

demo: all
	@sh scripts/demo.sh

# The batch report: figures, models, predictions and metrics in report/.
report: all
	@$(MAKE) -f scripts/report.mk report

install: all
	mkdir -p $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANPREFIX)/man1 $(DESTDIR)$(MANPREFIX)/man7
	for p in $(PROGS); do cp -f bin/$$p $(DESTDIR)$(BINDIR)/$$p; \
		chmod 755 $(DESTDIR)$(BINDIR)/$$p; done
	for p in $(PROGS); do cp -f man/$$p.1 $(DESTDIR)$(MANPREFIX)/man1/$$p.1; \
		chmod 644 $(DESTDIR)$(MANPREFIX)/man1/$$p.1; done
	cp -f man/erkit.7 $(DESTDIR)$(MANPREFIX)/man7/erkit.7
	chmod 644 $(DESTDIR)$(MANPREFIX)/man7/erkit.7

uninstall:
	for p in $(PROGS); do rm -f $(DESTDIR)$(BINDIR)/$$p \
		$(DESTDIR)$(MANPREFIX)/man1/$$p.1; done
	rm -f $(DESTDIR)$(MANPREFIX)/man7/erkit.7

clean:
	rm -rf obj obj-san bin report demo-out

.PHONY: all bin-links build-tests run-tests check bench demo report install \
	uninstall clean
