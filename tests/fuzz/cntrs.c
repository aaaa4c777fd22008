/*
 * The bounds of the coverage counters that -fsanitize=fuzzer puts in the
 * section __sancov_cntrs, for fuzz_prog.c.  Compiled without coverage: in
 * an instrumented file the coverage pass declares the same symbols itself,
 * and a second declaration there loses the counters' registration.
 */
#include <stddef.h>
#include <stdint.h>

uint8_t	*fuzz_counters(size_t *);

extern uint8_t __start___sancov_cntrs[] __attribute__((weak));
extern uint8_t __stop___sancov_cntrs[] __attribute__((weak));

uint8_t *
fuzz_counters(size_t *n)
{
	*n = (size_t)(__stop___sancov_cntrs - __start___sancov_cntrs);
	return __start___sancov_cntrs;
}
