# The README's command blocks as a man page of declared examples, for
# tests/examples.sh.  A block is a run of indented lines after a blank
# line, where the last line of text before it ends in a colon; each is
# declared in tests/examples-README by its first line (without the
# indentation), then the declarations of tests/examples.sh, one a line,
# without the ".\" ex: " (run, needs data, check CMD, ...), or
#   text          the block is not commands (a table, a list)
#   targets T...  the block lists make targets: run "make -s T" for each
# Usage: awk -v D=DIR -f tests/examples-readme.awk tests/examples-README README
FNR == NR {
	if ($0 ~ /^#/ || $0 ~ /^[ \t]*$/) next
	if ($0 ~ /^@ /) { key = substr($0, 3); declared[key] = 1; nk++; next }
	decl[key] = decl[key] $0 "\n"
	next
}
{ line[FNR] = $0; n = FNR }
END {
	for (i = 1; i <= n; i++) {
		s = line[i]
		if (s ~ /^[ \t]*$/) continue
		if (!(s ~ /^  +[^ ]/ && i > 1 && line[i - 1] ~ /^[ \t]*$/ && prev ~ /:$/)) {
			prev = s
			continue
		}
		ind = match(s, /[^ ]/) - 1
		key = substr(s, ind + 1)
		for (j = i; j <= n && line[j] !~ /^[ \t]*$/; j++)
			;
		prev = line[j - 1]
		if (!(key in declared)) {
			print "README:" i ": a block that tests/examples-README " \
			    "does not declare: " key >(D "/undeclared")
			i = j - 1
			continue
		}
		used[key] = 1
		k = split(decl[key], d, "\n")
		first = d[1]
		if (first == "text") { i = j - 1; continue }
		print ".\\\" ex: at " i
		if (first ~ /^targets /) {
			print ".\\\" ex: run"
			for (m = 2; m < k; m++) print ".\\\" ex: " d[m]
			print ".EX"
			nt = split(substr(first, 9), t, " ")
			for (m = 1; m <= nt; m++) print "make -s " t[m]
			print ".EE"
			i = j - 1
			continue
		}
		for (m = 1; m < k; m++) print ".\\\" ex: " d[m]
		print ".EX"
		for (m = i; m < j; m++) {
			s = substr(line[m], ind + 1)
			gsub(/\\/, "\\e", s)
			if (s ~ /^[.']/) s = "\\&" s
			print s
		}
		print ".EE"
		i = j - 1
	}
	for (key in declared)
		if (!(key in used))
			print "tests/examples-README: declares a block the README " \
			    "does not have: " key >(D "/undeclared")
}
