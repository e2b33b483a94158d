/* Paths as a person reads them in progress lines: relative to the working folder. */
#ifndef HFR_PATH_RELATIVE_H
#define HFR_PATH_RELATIVE_H

#include <stddef.h>

/* An absolute path as the shortest relative one from the working folder, lexically (with
 * "../" where it lies outside; links are not resolved, a display form only); a relative path,
 * or one the working folder cannot be read for, is copied as it is. */
void hfr_path_relative(const char *path, char *out, size_t size);

#endif
