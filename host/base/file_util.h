/* Small file helpers: whole-file reads, temp-then-rename writes, paths relative to a file. */
#ifndef HFR_FILE_UTIL_H
#define HFR_FILE_UTIL_H

#include <stddef.h>
#include <stdio.h>
#include <sys/types.h>

#include "base/error.h"

/* Reads a whole file into a NUL-terminated malloc'd buffer. */
HfrStatus hfr_file_read_all(const char *path, char **data, size_t *size, HfrError *err);
/* The same for a file of at most max bytes: a larger one fails before it is read. */
HfrStatus hfr_file_read_limited(const char *path, size_t max, char **data, size_t *size, HfrError *err);
/* Opens path for reading only if it is a regular file, without waiting on a FIFO; NULL
 * otherwise, with *kind (when not NULL) the st_mode of what is there (0 if nothing could be
 * opened: errno says why). */
FILE *hfr_file_open_regular(const char *path, mode_t *kind);
/* Fills tmp with a unique temporary name in the same folder as final_path, keeping
 * its extension last (OIIO picks the format from it): "dir/.name.tmp-PID-N.ext". */
HfrStatus hfr_file_temp_name(const char *final_path, char *tmp, size_t tmp_size, HfrError *err);
/* Renames tmp onto final_path (atomic on one file system); removes tmp on failure. */
HfrStatus hfr_file_commit(const char *tmp, const char *final_path, HfrError *err);
/* Writes data to path through a temp file, fsync and rename. */
HfrStatus hfr_file_write_atomic(const char *path, const void *data, size_t size, HfrError *err);
/* Resolves rel against the folder holding base_file (absolute rel is kept); malloc'd. */
char *hfr_path_relative_to(const char *base_file, const char *rel);
/* Fails with a clear message when the folder that would hold path is missing or not writable. */
HfrStatus hfr_file_check_writable_dir(const char *path, HfrError *err);
/* The same for an output whose missing folders hfr makes: the nearest folder above path that
 * exists must be a writable folder (checked before any work; nothing is made yet). */
HfrStatus hfr_file_check_output_dir(const char *path, HfrError *err);
/* Makes the missing folders above path (mode 0755), just before the output is written. */
HfrStatus hfr_file_make_output_dir(const char *path, HfrError *err);
/* hfr_file_check_output_dir for a folder that is itself the output (gen -o DIR). */
HfrStatus hfr_file_check_dir_creatable(const char *dir, HfrError *err);
int hfr_file_exists(const char *path);
/* 1 when both paths exist and name the same file (same device and inode: links, `..` and
 * hard links included), so an output can be refused when it would replace an input. */
int hfr_file_same(const char *a, const char *b);
/* mkdir -p: 1 when dir (and every folder above it) exists as a folder afterwards. */
int hfr_file_make_dirs(const char *dir);
int hfr_file_is_dir(const char *path);
/* 1 when path ends in ext (".png"), ignoring case. */
int hfr_file_has_extension(const char *path, const char *ext);
/* Registers a temp file so a SIGINT/SIGTERM handler can remove it; NULL unregisters the one
 * registered last (registrations nest). */
void hfr_file_track_temp(const char *tmp);
void hfr_file_remove_tracked_temps(void);

#endif
