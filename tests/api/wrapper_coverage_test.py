"""Every function lantern.h declares has a wrapper in lantern.hpp (the
wrapper calls it by name), so a C++ host never has to drop to the C API.
  wrapper_coverage_test.py lantern.h lantern.hpp"""
import re
import sys

header, wrapper = (open(p).read() for p in sys.argv[1:3])
declared = re.findall(r"^LTN_API\s+[^;(]*?\b(ltn\w+)\s*\(", header, re.M)
missing = [name for name in declared if not re.search(r"\b%s\b" % name, wrapper)]  # called, or passed to enumerate()
print("%d functions in lantern.h, %d without a wrapper in lantern.hpp" % (len(declared), len(missing)))
for name in missing:
    print("  no wrapper calls", name)
sys.exit(1 if missing or len(declared) < 40 else 0)
