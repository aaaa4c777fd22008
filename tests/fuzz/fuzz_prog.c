/*
 * libFuzzer harness for one program's whole record path: its main,
 * compiled with -Dmain=erkit_main (FUZZ_PROG names it), runs on the fuzz
 * input as its command line and standard input:
 *
 *	line 1		the arguments, separated by spaces
 *	[FUZZ_MODEL]	a model file, up to a line "%%" (its path replaces
 *			every argument "@")
 *	the rest	standard input
 *
 * The programs end by exit() on errors and keep state in statics, so each
 * input runs in a child process (fork): a crash, a sanitizer report, a
 * leak (checked before the child ends) or a hang (10 s) kills only the
 * child, and the parent turns that into a libFuzzer crash with this
 * input.  Exit statuses 0, 1 and 2 are the programs' own.  A leak check
 * costs some 60 ms, ten runs, so it is made on every ERKIT_FUZZ_LEAKS-th
 * run (default 8; 1 for every run, as make fuzz replays its corpus).  The
 * child's
 * coverage counters are copied back into the parent's through shared
 * memory, so libFuzzer still sees what each input reached.  The
 * program's output goes to a memory file of at most 16 MB (a write error
 * beyond, as on a full disk), its messages to /dev/null, the sanitizers'
 * reports to the real standard error; files it writes (erfit -o) land in
 * a scratch directory emptied after each run.
 */
#define _GNU_SOURCE
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define MAXARGS	32
#define HANG_S	10

int	LLVMFuzzerTestOneInput(const uint8_t *, size_t);
int	LLVMFuzzerInitialize(int *, char ***);
int	erkit_main(int, char **);
void	__wrap_exit(int) __attribute__((noreturn));
void	__real_exit(int) __attribute__((noreturn));

/* from the sanitizer runtimes */
void	__sanitizer_set_report_fd(void *) __attribute__((weak));
int	__lsan_do_recoverable_leak_check(void) __attribute__((weak));
const char *__asan_default_options(void);
uint8_t	*fuzz_counters(size_t *);	/* cntrs.c */

static void	child_end(int) __attribute__((noreturn));
static void	empty_scratch(void);

struct shared {
	int copied;		/* the child's counters are in cntrs */
	uint8_t cntrs[];
};

static struct shared *sh;
static uint8_t *cntrs;
static size_t ncntrs;
static int in_child, report_fd = -1, stdin_fd = -1, model_fd = -1;
static long leak_period = 8, nrun;
static int check_leaks;
static char scratch[] = "/tmp/erkit-fuzz-XXXXXX";

/* a too big allocation is the program's "out of memory", not a crash */
const char *
__asan_default_options(void)
{
	return "allocator_may_return_null=1";
}

int
LLVMFuzzerInitialize(int *argc, char ***argv)
{
	const char *lp = getenv("ERKIT_FUZZ_LEAKS");

	(void)argc;
	(void)argv;
	if (lp != NULL && atol(lp) > 0)
		leak_period = atol(lp);
	cntrs = fuzz_counters(&ncntrs);
	sh = mmap(NULL, sizeof(*sh) + ncntrs, PROT_READ | PROT_WRITE,
	    MAP_SHARED | MAP_ANONYMOUS, -1, 0);
	if (sh == MAP_FAILED || mkdtemp(scratch) == NULL)
		abort();
	report_fd = dup(2);
	stdin_fd = memfd_create("fuzz-stdin", 0);
	model_fd = memfd_create("fuzz-model", 0);
	if (report_fd < 0 || stdin_fd < 0 || model_fd < 0)
		abort();
	return 0;
}

static void
empty_scratch(void)
{
	struct dirent *de;
	DIR *d;

	if ((d = opendir(scratch)) == NULL)
		return;
	while ((de = readdir(d)) != NULL)
		if (strcmp(de->d_name, ".") != 0 && strcmp(de->d_name, "..") != 0)
			unlinkat(dirfd(d), de->d_name, 0);
	closedir(d);
}

/* The end of a run in the child: leaks, coverage, then its status. */
static void
child_end(int status)
{
	fflush(NULL);
	if (check_leaks && __lsan_do_recoverable_leak_check &&
	    __lsan_do_recoverable_leak_check() != 0)
		status = 86;
	if (ncntrs > 0) {
		memcpy(sh->cntrs, cntrs, ncntrs);
		sh->copied = 1;
	}
	_exit(status);
}

void
__wrap_exit(int status)
{
	if (in_child)
		child_end(status);
	__real_exit(status);
}

static void
load(int fd, const uint8_t *p, size_t n)
{
	if (ftruncate(fd, 0) != 0 || (n > 0 && pwrite(fd, p, n, 0) !=
	    (ssize_t)n) || lseek(fd, 0, SEEK_SET) != 0)
		abort();
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static char argbuf[4096], modelpath[64];
	char *argv[MAXARGS + 2], *p;
	const uint8_t *nl, *rest, *end = data + size;
	struct rlimit rl;
	size_t n;
	int argc = 0, st, out;
	pid_t pid;

	/* the arguments */
	nl = memchr(data, '\n', size);
	n = nl ? (size_t)(nl - data) : size;
	if (n >= sizeof(argbuf) || memchr(data, '\0', n) != NULL)
		return -1;
	memcpy(argbuf, data, n);
	argbuf[n] = '\0';
	rest = nl ? nl + 1 : end;
	snprintf(modelpath, sizeof(modelpath), "/proc/self/fd/%d", model_fd);
	argv[argc++] = FUZZ_PROG;
	for (p = strtok(argbuf, " "); p; p = strtok(NULL, " ")) {
		if (argc > MAXARGS)
			return -1;
		argv[argc++] = strcmp(p, "@") == 0 && FUZZ_MODEL ? modelpath :
		    p;
	}
	argv[argc] = NULL;
	/* the model file */
	if (FUZZ_MODEL) {
		const uint8_t *m = rest, *q;

		for (q = rest; q < end; q = nl + 1) {
			nl = memchr(q, '\n', (size_t)(end - q));
			if (nl == NULL) {
				q = end;
				break;
			}
			if (nl - q == 2 && q[0] == '%' && q[1] == '%')
				break;
		}
		load(model_fd, m, (size_t)(q - m));
		rest = q < end ? q + 3 : end;
	}
	load(stdin_fd, rest, (size_t)(end - rest));
	sh->copied = 0;
	check_leaks = nrun++ % leak_period == 0;
	fflush(NULL);
	if ((pid = fork()) < 0)
		abort();
	if (pid == 0) {
		in_child = 1;
		if (__sanitizer_set_report_fd)
			__sanitizer_set_report_fd((void *)(intptr_t)report_fd);
		out = memfd_create("fuzz-stdout", 0);
		if (out < 0 || dup2(stdin_fd, 0) < 0 || dup2(out, 1) < 0 ||
		    (st = open("/dev/null", O_WRONLY)) < 0 || dup2(st, 2) < 0 ||
		    chdir(scratch) != 0)
			_exit(99);
		rl.rlim_cur = rl.rlim_max = 16 << 20;
		setrlimit(RLIMIT_FSIZE, &rl);
		signal(SIGXFSZ, SIG_IGN);
		alarm(HANG_S);
		child_end(erkit_main(argc, argv));
	}
	while (waitpid(pid, &st, 0) < 0)
		;
	if (sh->copied)
		memcpy(cntrs, sh->cntrs, ncntrs);
	empty_scratch();
	if (WIFEXITED(st) && WEXITSTATUS(st) <= 2)
		return 0;
	if (WIFSIGNALED(st))
		fprintf(stderr, "%s: child killed by signal %d%s\n", FUZZ_PROG,
		    WTERMSIG(st), WTERMSIG(st) == SIGALRM ? " (a hang of "
		    "10 s)" : "");
	else
		fprintf(stderr, "%s: child exit status %d%s\n", FUZZ_PROG,
		    WEXITSTATUS(st), WEXITSTATUS(st) == 86 ? " (leaks)" : "");
	abort();
}
