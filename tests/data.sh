# Sourced by the test scripts: where the measured records are.
#
# ERKIT_DATA names the directory that holds the records (mr-sine/,
# mr-quake/, mr-random/, mr-rheometer/, ground-motion/); when it is unset,
# ../shared/data beside the project is used if it is there.  A clone
# without them passes make check with the tests that read them skipped by
# name; with ERKIT_NEED_DATA=1 (CI) missing records are an error.
#
# erkit_data TMPDIR sets
#   ERKIT_DATA  that directory, or empty when there are no records
#   SHARED      a directory whose data/ is ERKIT_DATA (what the unit tests
#               and the cases' cmd files read), unset without records
# and returns 1 when the records are needed and missing.  ERKIT_DATA_HINT
# says how to get them.
ERKIT_DATA_HINT='set ERKIT_DATA=DIR or put the records in ../shared/data (README, "Measured records", says where they come from)'

erkit_data_ok() {	# DIR: does it hold the records?
	[ -d "$1/mr-sine" ] && [ -d "$1/mr-quake" ] && [ -d "$1/mr-rheometer" ] &&
	    [ -d "$1/mr-random" ]
}

erkit_data() {
	_top=$(cd "$(dirname "$0")/.." && pwd)
	unset SHARED
	if [ -n "${ERKIT_DATA:-}" ]; then
		if ! erkit_data_ok "$ERKIT_DATA"; then
			echo "ERKIT_DATA=$ERKIT_DATA: no mr-sine, mr-quake," \
			    "mr-rheometer and mr-random there" >&2
			return 1
		fi
		ERKIT_DATA=$(cd "$ERKIT_DATA" && pwd)
	elif erkit_data_ok "$_top/../shared/data"; then
		ERKIT_DATA=$(cd "$_top/../shared/data" && pwd)
	else
		ERKIT_DATA=
		export ERKIT_DATA
		if [ "${ERKIT_NEED_DATA:-0}" = 1 ]; then
			echo "ERKIT_NEED_DATA=1 but no measured records:" \
			    "$ERKIT_DATA_HINT" >&2
			return 1
		fi
		return 0
	fi
	if [ "$(basename "$ERKIT_DATA")" = data ]; then
		SHARED=$(dirname "$ERKIT_DATA")
	else
		mkdir -p "$1/shared"
		ln -s "$ERKIT_DATA" "$1/shared/data"
		SHARED=$1/shared
	fi
	export ERKIT_DATA SHARED
}
