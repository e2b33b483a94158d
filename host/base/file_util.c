#define _XOPEN_SOURCE 700 /* realpath */
#include "base/file_util.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

/* What kind of thing a path names, for messages. */
static const char *kind_of(mode_t mode)
{
    return S_ISDIR(mode)    ? "a folder"
           : S_ISCHR(mode)  ? "a character device"
           : S_ISBLK(mode)  ? "a block device"
           : S_ISFIFO(mode) ? "a FIFO"
           : S_ISSOCK(mode) ? "a socket"
                            : "not a regular file";
}

FILE *hfr_file_open_regular(const char *path, mode_t *kind)
{
    /* O_NONBLOCK: opening a FIFO for reading would wait for a writer, maybe for ever */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (kind)
        *kind = 0;
    if (fd < 0)
        return NULL;
    struct stat st;
    int known = fstat(fd, &st) == 0;
    if (!known || !S_ISREG(st.st_mode)) {
        if (kind && known)
            *kind = st.st_mode;
        close(fd);
        errno = EINVAL;
        return NULL;
    }
    int flags = fcntl(fd, F_GETFL);
    FILE *f = flags >= 0 && fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) == 0 ? fdopen(fd, "rb") : NULL;
    if (!f)
        close(fd);
    return f;
}

HfrStatus hfr_file_read_limited(const char *path, size_t max, char **data, size_t *size, HfrError *err)
{
    *data = NULL;
    if (size)
        *size = 0;
    mode_t kind;
    FILE *f = hfr_file_open_regular(path, &kind);
    if (!f && kind)
        return hfr_error_set(err, HFR_ERR_IO, "%s: %s, not a regular file", path, kind_of(kind));
    if (!f)
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    struct stat st;
    if (fstat(fileno(f), &st) != 0 || (unsigned long long)st.st_size > max) {
        fclose(f);
        return hfr_error_set(err, HFR_ERR_IO, "%s: %lld bytes, over the %zu bytes this file may hold",
                             path, (long long)st.st_size, max);
    }
    char *buf = malloc((size_t)st.st_size + 1);
    size_t got = buf ? fread(buf, 1, (size_t)st.st_size, f) : 0;
    int failed = !buf || ferror(f);
    fclose(f);
    if (failed) {
        free(buf);
        return hfr_error_set(err, HFR_ERR_IO, "%s: read failed", path);
    }
    buf[got] = '\0';
    *data = buf;
    if (size)
        *size = got;
    return HFR_OK;
}

HfrStatus hfr_file_read_all(const char *path, char **data, size_t *size, HfrError *err)
{
    return hfr_file_read_limited(path, SIZE_MAX - 1, data, size, err);
}

/* The file an output to final_path replaces: final_path itself when nothing or a regular file
 * is there; the file a symbolic link points to when it is one to a regular file (the link
 * stays and names the new file, docs/decisions.md); anything else (a device such as /dev/full,
 * a FIFO, a folder, a link to one of them) is refused, since renaming over it would replace
 * it with a regular file (issue 17). */
static HfrStatus output_target(const char *final_path, char *target, size_t size, HfrError *err)
{
    struct stat st;
    if (lstat(final_path, &st) != 0 || S_ISREG(st.st_mode)) {
        snprintf(target, size, "%s", final_path);
        return strlen(final_path) < size ? HFR_OK : hfr_error_set(err, HFR_ERR_IO, "%s: path too long", final_path);
    }
    int link = S_ISLNK(st.st_mode);
    if (link && stat(final_path, &st) == 0 && S_ISREG(st.st_mode)) {
        char resolved[PATH_MAX];
        if (!realpath(final_path, resolved) || strlen(resolved) >= size)
            return hfr_error_set(err, HFR_ERR_IO, "%s: cannot resolve the link: %s", final_path, strerror(errno));
        snprintf(target, size, "%s", resolved);
        return HFR_OK;
    }
    if (link && stat(final_path, &st) != 0)
        return hfr_error_set(err, HFR_ERR_IO, "%s: a symbolic link to nothing: hfr writes through a link only to a regular file",
                             final_path);
    return hfr_error_set(err, HFR_ERR_IO, "%s: %s%s: hfr replaces only regular files", final_path,
                         link ? "a symbolic link to " : "is ", kind_of(st.st_mode));
}

/* Whether name is a temp file of ours (".<base>.tmp-<pid>-<n>[.ext]") whose process is gone:
 * left by a run that was killed (SIGKILL, a crash) before it could remove it. */
static int stale_temp(const char *name)
{
    const char *tag = name[0] == '.' ? strstr(name, ".tmp-") : NULL;
    if (!tag)
        return 0;
    char *end;
    long pid = strtol(tag + 5, &end, 10);
    if (pid <= 0 || *end != '-' || pid == (long)getpid())
        return 0;
    strtoul(end + 1, &end, 10);
    if (*end != '\0' && *end != '.')
        return 0;
    return kill((pid_t)pid, 0) != 0 && errno == ESRCH;
}

/* Removes the stale temp files of ours in dir ("" for the current folder), once a folder per
 * process: the folders already cleaned are remembered (up to HFR_TEMP_FOLDERS; past that none
 * is cleaned again), so a command that writes by turns into a results folder and an images
 * folder (compare) does not read either folder again for every file it writes. */
#define HFR_TEMP_FOLDERS 16
static void remove_stale_temps(const char *dir, size_t dir_len)
{
    static char done[HFR_TEMP_FOLDERS][PATH_MAX];
    static int done_count;
    char folder[PATH_MAX], path[PATH_MAX];
    if (dir_len >= sizeof folder)
        return;
    snprintf(folder, sizeof folder, "%.*s", (int)dir_len, dir);
    for (int i = 0; i < done_count; i++)
        if (strcmp(done[i], folder) == 0)
            return;
    if (done_count == HFR_TEMP_FOLDERS)
        return;
    snprintf(done[done_count++], sizeof done[0], "%s", folder);
    DIR *d = opendir(dir_len ? folder : ".");
    if (!d)
        return;
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        struct stat st;
        if (!stale_temp(e->d_name) ||
            snprintf(path, sizeof path, "%s%s", folder, e->d_name) >= (int)sizeof path ||
            lstat(path, &st) != 0 || !S_ISREG(st.st_mode))
            continue;
        remove(path);
    }
    closedir(d);
}

HfrStatus hfr_file_temp_name(const char *final_path, char *tmp, size_t tmp_size, HfrError *err)
{
    char target[PATH_MAX];
    if (output_target(final_path, target, sizeof target, err) != HFR_OK)
        return err->status;
    final_path = target;
    static unsigned counter;
    const char *slash = strrchr(final_path, '/');
    const char *base = slash ? slash + 1 : final_path;
    const char *dot = strrchr(base, '.');
    const char *ext = dot ? dot : "";
    int dir_len = (int)(base - final_path);
    int base_len = (int)((dot ? dot : base + strlen(base)) - base);
    remove_stale_temps(final_path, (size_t)dir_len);
    char tag[48];
    int tag_len = snprintf(tag, sizeof tag, ".tmp-%ld-%u", (long)getpid(), counter++);
    /* the temp name must fit NAME_MAX too, where a legal final name nearly fills it: the base is
     * cut short then (the temp's name is never shown: it is renamed or removed) */
    int room = NAME_MAX - 1 - tag_len - (int)strlen(ext);
    if (room < 1)
        return hfr_error_set(err, HFR_ERR_IO, "%s: file name too long", final_path);
    if (base_len > room)
        base_len = room;
    int n = snprintf(tmp, tmp_size, "%.*s.%.*s%s%s", dir_len, final_path, base_len, base, tag, ext);
    if (n < 0 || (size_t)n >= tmp_size)
        return hfr_error_set(err, HFR_ERR_IO, "%s: path too long", final_path);
    return HFR_OK;
}

HfrStatus hfr_file_commit(const char *tmp, const char *final_path, HfrError *err)
{
    char target[PATH_MAX];
    if (output_target(final_path, target, sizeof target, err) != HFR_OK) {
        remove(tmp); /* something not a file appeared at the name since the temp was made */
        return err->status;
    }
    if (rename(tmp, target) != 0) {
        int e = errno;
        remove(tmp);
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot write: %s", final_path, strerror(e));
    }
    return HFR_OK;
}

HfrStatus hfr_file_write_atomic(const char *path, const void *data, size_t size, HfrError *err)
{
    char tmp[4096];
    if (hfr_file_temp_name(path, tmp, sizeof tmp, err) != HFR_OK)
        return err->status;
    FILE *f = fopen(tmp, "wb");
    if (!f)
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
    hfr_file_track_temp(tmp);
    size_t put = fwrite(data, 1, size, f);
    /* fsync before the rename: after a crash the final name holds the old file or the whole
     * new one, never a renamed but still empty one (ext4's delayed allocation) */
    int failed = put != size || fflush(f) != 0 || fsync(fileno(f)) != 0;
    int e = errno;
    if (fclose(f) != 0 && !failed) /* NFS reports a failed write-back at close */
        failed = 1, e = errno;
    hfr_file_track_temp(NULL);
    if (failed) {
        remove(tmp);
        return hfr_error_set(err, HFR_ERR_IO, "%s: write failed: %s", path, strerror(e));
    }
    return hfr_file_commit(tmp, path, err);
}

int hfr_file_make_dirs(const char *dir)
{
    char path[4096];
    if (snprintf(path, sizeof path, "%s", dir) >= (int)sizeof path)
        return 0;
    for (char *p = path + 1; *p; p++)
        if (*p == '/') {
            *p = '\0';
            if (mkdir(path, 0755) != 0 && errno != EEXIST)
                return 0;
            *p = '/';
        }
    return (mkdir(path, 0755) == 0 || errno == EEXIST) && hfr_file_is_dir(path);
}

char *hfr_path_relative_to(const char *base_file, const char *rel)
{
    const char *slash = strrchr(base_file, '/');
    size_t dir_len = (rel[0] == '/' || !slash) ? 0 : (size_t)(slash - base_file) + 1;
    char *out = malloc(dir_len + strlen(rel) + 1);
    if (!out)
        return NULL;
    memcpy(out, base_file, dir_len);
    strcpy(out + dir_len, rel);
    return out;
}

HfrStatus hfr_file_check_writable_dir(const char *path, HfrError *err)
{
    const char *slash = strrchr(path, '/');
    char dir[4096];
    if (!slash)
        strcpy(dir, ".");
    else
        snprintf(dir, sizeof dir, "%.*s", (int)(slash - path) + (slash == path), path);
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))
        return hfr_error_set(err, HFR_ERR_IO, "%s: output folder %s does not exist", path, dir);
    if (access(dir, W_OK) != 0)
        return hfr_error_set(err, HFR_ERR_IO, "%s: output folder %s is not writable", path, dir);
    return HFR_OK;
}

/* The folder holding path: "." for a bare name, "/" for a file at the root. */
static void parent_of(const char *path, char *dir, size_t size)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(dir, size, ".");
    else
        snprintf(dir, size, "%.*s", (int)(slash - path) + (slash == path), path);
}

/* named: the output the message is about (the folder itself, or a file in it). */
static HfrStatus check_creatable(const char *dir, const char *named, HfrError *err)
{
    char at[4096];
    snprintf(at, sizeof at, "%s", dir);
    struct stat st;
    /* up to the nearest thing that exists: the folders below it are the ones to make */
    while (stat(at, &st) != 0 && (errno == ENOENT || errno == ENOTDIR) && strcmp(at, ".") != 0 &&
           strcmp(at, "/") != 0) {
        char up[4096];
        parent_of(at, up, sizeof up);
        snprintf(at, sizeof at, "%s", up);
    }
    if (stat(at, &st) != 0)
        return hfr_error_set(err, HFR_ERR_IO, "%s: output folder %s: %s", named, at, strerror(errno));
    if (!S_ISDIR(st.st_mode))
        return hfr_error_set(err, HFR_ERR_IO, "%s: output folder %s is not a folder", named, at);
    if (access(at, W_OK) != 0)
        return hfr_error_set(err, HFR_ERR_IO, "%s: output folder %s is not writable", named, at);
    return HFR_OK;
}

HfrStatus hfr_file_check_dir_creatable(const char *dir, HfrError *err)
{
    return check_creatable(dir, dir, err);
}

HfrStatus hfr_file_check_output_dir(const char *path, HfrError *err)
{
    char dir[4096];
    parent_of(path, dir, sizeof dir);
    return check_creatable(dir, path, err);
}

HfrStatus hfr_file_make_output_dir(const char *path, HfrError *err)
{
    char dir[4096];
    parent_of(path, dir, sizeof dir);
    if (hfr_file_is_dir(dir) || hfr_file_make_dirs(dir))
        return HFR_OK;
    return hfr_error_set(err, HFR_ERR_IO, "%s: cannot create the output folder %s: %s", path, dir,
                         strerror(errno));
}

int hfr_file_is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

int hfr_file_has_extension(const char *path, const char *ext)
{
    size_t n = strlen(path), m = strlen(ext);
    return n > m && strcasecmp(path + n - m, ext) == 0;
}

int hfr_file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* Temp files in flight, innermost last (a staged output holds its own writer's temp while
 * it is written). The signal handler only calls unlink(). */
#define MAX_TRACKED 8
static char tracked[MAX_TRACKED][4096];
static volatile sig_atomic_t tracked_count;

void hfr_file_track_temp(const char *tmp)
{
    if (!tmp) {
        if (tracked_count > 0)
            tracked_count--;
        return;
    }
    if (tracked_count >= MAX_TRACKED)
        return;
    snprintf(tracked[tracked_count], sizeof tracked[0], "%s", tmp);
    tracked_count++;
}

void hfr_file_remove_tracked_temps(void)
{
    for (int i = 0; i < tracked_count; i++)
        unlink(tracked[i]);
}

int hfr_file_same(const char *a, const char *b)
{
    struct stat sa, sb;
    return a && b && *a && *b && stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}
