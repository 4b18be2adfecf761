# Sourced by the bad-input scripts: `expect CODES PATTERN -- command...` runs
# the command and counts a failure unless its exit status matches CODES (an
# extended regex, e.g. 1 or 105|2) and its output matches PATTERN. A crash
# exits with 128 + the signal and matches no wanted code. `expect_summary`
# prints the counts and fails if any expectation failed.
failures=0
passes=0

expect() {
  local want_code=$1 want_msg=$2
  shift 3
  local out code
  out=$("$@" 2>&1)
  code=$?
  if [[ ! $code =~ ^($want_code)$ ]] || ! grep -qE -- "$want_msg" <<<"$out"; then
    echo "FAIL: $* -> exit $code, wanted $want_code and /$want_msg/; output:"
    echo "$out" | head -5
    failures=$((failures + 1))
  else
    passes=$((passes + 1))
  fi
}

expect_summary() {
  echo "$passes passed, $failures failed"
  [[ $failures -eq 0 ]]
}
