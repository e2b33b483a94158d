/* Paths on standard output, one a line, for scripts to read: a name holding a newline or
 * another control character would read as two paths, so such a name is printed quoted, with C
 * escapes ("a\nb.png"); every other name is printed as it is. */
#ifndef HFR_PATH_PRINT_H
#define HFR_PATH_PRINT_H

#include <stdio.h>

/* Writes path and a newline to out, quoted when it needs to be. */
void hfr_path_print(FILE *out, const char *path);

#endif
