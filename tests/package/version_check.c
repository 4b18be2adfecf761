/* A host built by pkg-config alone: the library it loads must be the one
 * whose header it was compiled against. */
#include <lantern/lantern.h>
#include <stdio.h>

int main(void) {
  int library = ltnGetVersion();
  if (library != LANTERN_VERSION) {
    fprintf(stderr, "version_check: liblantern says %d, lantern.h says %d\n", library, LANTERN_VERSION);
    return 1;
  }
  printf("version_check: liblantern %d = lantern.h %d\n", library, LANTERN_VERSION);
  return 0;
}
