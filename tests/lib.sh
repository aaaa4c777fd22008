# Sourced by the test scripts of tests/ once they know the project's
# directory:   top=$(cd "$(dirname "$0")/.." && pwd); . "$top/tests/lib.sh"
# It exports LC_ALL=C and gives:
#
#   test_tmp NAME   a scratch directory $tmp (erkit-NAME.XXXXXX in
#                   $TMPDIR or /tmp), removed when the script ends; an
#                   interrupt ends the script with status 130
#   test_builddir   $B, the build directory, made absolute (relative
#                   names are in $top)
#   test_path       the programs and test tools of $B first on PATH
#   test_workers N FUNCTION [ARG ...]
#                   runs FUNCTION I ARG ... for I = 1 .. N at once and
#                   waits for them all; each takes the jobs no other has
#                   claimed (mkdir "$tmp/claim/KEY" succeeds for one only)
#   hand_model FILE a copy of tests/cases/hand.model, the hand-written
#                   erfit model f(x, v) = 1.5 - 2 T1(x) + 0.25 T2(x) T1(v'),
#                   x in [-1, 1], v in [0, 2], v' = v - 1
LC_ALL=C
export LC_ALL

test_tmp() {
	tmp=$(mktemp -d "${TMPDIR:-/tmp}/erkit-$1.XXXXXX") || exit 1
	trap 'rm -rf "$tmp"' EXIT
	trap 'exit 130' INT TERM
}

test_builddir() {
	case $B in /*) ;; *) B=$top/$B ;; esac
}

test_path() {
	PATH=$B/bin:$B/tests:$PATH
	export PATH
}

test_workers() {
	_n=$1 _f=$2
	shift 2
	_i=1
	while [ $_i -le "$_n" ]; do
		"$_f" $_i "$@" &
		_i=$((_i + 1))
	done
	wait
}

hand_model() {
	cp "$top/tests/cases/hand.model" "$1"
}
