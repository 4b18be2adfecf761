/* Compiled with -std=c99 -pedantic -Wall -Werror: lantern.h must stay valid C99. */
#include <lantern/lantern.h>

int lantern_header_is_c99(void) {
  LTNProgress p;
  LTNStatisticInfo s;
  LTNSceneInfo i;
  LTNParameterInfo q;
  (void)p;
  (void)s;
  (void)i;
  (void)q;
  return LANTERN_VERSION + (int)LTN_ERROR_UNKNOWN_PARAMETER;
}
