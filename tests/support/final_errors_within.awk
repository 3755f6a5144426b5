# Reads the CSV of `aiauv-sim summary --format csv` for one run and passes (exit 0) when the run
# completed and every task group's final error (the `<group>.final_error` columns, except those
# whose name matches the regular expression `skip`) is at most `tol`; prints one line per group.
# Used by tests/vms_regression.sh and tests/sdk_example.sh:
#   awk -F, -v tol=1e-3 -v skip='^joint_centre\.' -f tests/support/final_errors_within.awk S.csv
NR == 1 { for (i = 1; i <= NF; ++i) col[i] = $i; n = NF; next }
NR == 2 {
  for (i = 1; i <= n; ++i) {
    if (col[i] == "status") status = $i
    if (col[i] !~ /\.final_error$/ || (skip != "" && col[i] ~ skip)) continue
    checked++
    bad = ($i == "" || $i + 0 > tol)
    printf "  %-40s %-12s %s\n", col[i], $i, bad ? "> " tol " FAIL" : "ok"
    if (bad) failed++
  }
}
END {
  if (status != "completed") { print "  status " status " (expected completed)"; exit 1 }
  if (checked == 0) { print "  no task final errors in the summary"; exit 1 }
  exit failed > 0
}
