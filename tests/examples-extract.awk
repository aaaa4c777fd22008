# Split a man page's example blocks for tests/examples.sh.
# Usage: awk -v D=DIR -f tests/examples-extract.awk PAGE
# For the N-th declared .EX/.EE block it writes, in DIR:
#   N.kind   run, session or output           N.line   its .EX line
#   N.body   the block as a reader sees it (roff escapes undone)
#   N.needs  N.setup  N.check  N.status       (the declarations, if any)
#   N.cK N.oK  (session blocks) command K and the output shown after it
# and in DIR/undeclared the lines of EXAMPLES blocks that declare nothing.
# The declarations are roff comments between the previous .EE and the .EX:
#   .\" ex: run | session | output    .\" ex: needs data | gnuplot ...
#   .\" ex: setup CMD    .\" ex: check CMD    .\" ex: status N
#   .\" ex: at N         (the line to name in messages, for the README)
function unroff(s) {
	gsub(/\\-/, "-", s)
	gsub(/\\\(aq/, "'", s)
	gsub(/\\\(dq/, "\"", s)
	gsub(/\\\(ha/, "^", s)
	gsub(/\\\(ti/, "~", s)
	gsub(/\\\(en/, "-", s)
	gsub(/\\\(rs/, "\\", s)
	gsub(/\\&/, "", s)
	gsub(/\\e/, "\\", s)
	return s
}
function reset() {
	kind = ""; needs = ""; setup = ""; check = ""; status = ""; at = ""
}
# does the shell command text c go on (an open quote, a trailing \ or |,
# && or ||, or a here-document not yet ended)?
function goes_on(c,    i, ch, q, n, w, rest, ph, j, line) {
	q = ""; ph = ""
	n = length(c)
	for (i = 1; i <= n; i++) {
		ch = substr(c, i, 1)
		if (q == "'") { if (ch == "'") q = ""; continue }
		if (q == "\"") {
			if (ch == "\\") i++
			else if (ch == "\"") q = ""
			continue
		}
		if (ch == "\n" && ph != "") {
			# the here-document's body, up to its word alone on a line
			for (;;) {
				j = index(substr(c, i + 1), "\n")
				line = j ? substr(c, i + 1, j - 1) : substr(c, i + 1)
				if (line == ph) { i += j ? j : length(line) + 1; ph = ""; break }
				if (!j) return 1
				i += j
			}
			continue
		}
		if (ch == "\\") { i++; continue }
		if (ch == "'" || ch == "\"") { q = ch; continue }
		if (ch == "#" && (i == 1 || substr(c, i - 1, 1) ~ /[ \t\n]/)) {
			while (i < n && substr(c, i + 1, 1) != "\n") i++
			continue
		}
		if (substr(c, i, 2) == "<<") {
			rest = substr(c, i + 2)
			sub(/^-?[ \t]*/, "", rest)
			sub(/^['"]/, "", rest)
			w = rest
			sub(/[^A-Za-z0-9_].*/, "", w)
			ph = w
			i++
		}
	}
	if (q != "" || ph != "")
		return 1
	return c ~ /(\\|\||&&)[ \t]*$/
}
BEGIN { reset(); n = 0 }
/^\.SH/ { inex = $0 ~ /^\.SH "?EXAMPLES"?$/ }
/^\.\\" ex: / {
	a = substr($0, 9)
	kw = a; sub(/ .*/, "", kw)
	rest = a; sub(/^[^ ]*[ ]?/, "", rest)
	if (kw == "run" || kw == "session" || kw == "output") kind = kw
	else if (kw == "needs") needs = needs rest " "
	else if (kw == "setup") setup = setup rest "\n"
	else if (kw == "check") check = check rest "\n"
	else if (kw == "status") status = rest
	else if (kw == "at") at = rest
	else print FILENAME ":" FNR ": unknown declaration: " kw >(D "/undeclared")
	next
}
/^\.EX/ {
	inb = 1
	if (kind == "") {
		if (inex)
			print FILENAME ":" FNR ": an example that declares " \
			    "nothing (.\\\" ex: run, session or output)" >(D "/undeclared")
		skipb = 1
		reset()
		next
	}
	skipb = 0
	n++
	f = D "/" n
	print kind >(f ".kind"); close(f ".kind")
	print (at != "" ? at : FNR) >(f ".line"); close(f ".line")
	printf "%s", needs >(f ".needs"); close(f ".needs")
	printf "%s", setup >(f ".setup"); close(f ".setup")
	printf "%s", check >(f ".check"); close(f ".check")
	if (status != "") { print status >(f ".status"); close(f ".status") }
	printf "" >(f ".body")
	bkind = kind
	k = 0; incmd = 0
	reset()
	next
}
/^\.EE/ {
	if (inb && !skipb) {
		close(f ".body")
		if (bkind == "session") { close(f ".c" k); close(f ".o" k) }
	}
	inb = 0
	next
}
inb && !skipb {
	s = unroff($0)
	print s >(f ".body")
	if (bkind != "session")
		next
	if (incmd) {
		cmd = cmd "\n" s
		print s >(f ".c" k)
		incmd = goes_on(cmd)
		next
	}
	if (s ~ /^\$ /) {
		if (k) { close(f ".c" k); close(f ".o" k) }
		k++
		s = substr(s, 3)
		print s >(f ".c" k)
		printf "" >(f ".o" k)
		cmd = s
		incmd = goes_on(cmd)
		next
	}
	if (k == 0) {
		print FILENAME ":" FNR ": a session line before the first $ " \
		    "command" >(D "/undeclared")
		next
	}
	print s >(f ".o" k)
}
