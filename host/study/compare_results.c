#define _POSIX_C_SOURCE 200809L
#include "study/compare_results.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/file_util.h"

#define COLUMN_COUNT 30
#define FIELD_MAX 4608

static const struct Column {
    const char *name;
    int is_string;
} columns[COLUMN_COUNT] = {
    {"config", 1}, {"scene", 1}, {"map", 1}, {"angle_deg", 0}, {"technique", 1}, {"steps", 1},
    {"refine", 1}, {"width", 0}, {"height", 0}, {"texels_u", 0}, {"texels_v", 0},
    {"ref_pixels", 0}, {"rms_uv_texels", 0}, {"max_uv_texels", 0}, {"mean_depth_err", 0},
    {"max_depth_err", 0}, {"mean_depth_err_pct", 0}, {"max_depth_err_pct", 0},
    {"layer_error_pct", 0}, {"rms_uv_texels_no_layer", 0}, {"silhouette_pct", 0},
    {"fetches_mean", 0}, {"fetches_p99", 0}, {"fetches_max", 0}, {"kernel_ms", 0},
    {"device", 1},
    /* schema 2: appended, so a schema-1 file's header differs and it is refused, not mixed */
    {"tess", 1}, {"triangles", 0}, {"device_mb", 0}, {"frame_ms", 0},
};

/* One row as text, the form both files are written from (so they always agree). */
typedef struct Fields {
    char v[COLUMN_COUNT][FIELD_MAX];
} Fields;

const char *hfr_compare_results_header(void)
{
    static char header[1024];
    if (!header[0])
        for (int i = 0; i < COLUMN_COUNT; i++) {
            if (i)
                strcat(header, ",");
            strcat(header, columns[i].name);
        }
    return header;
}

/* Non-finite numbers are written empty (CSV) and null (JSON): neither format has NaN. */
static void number(char *out, double v)
{
    if (isfinite(v))
        snprintf(out, FIELD_MAX, "%.9g", v);
    else
        out[0] = '\0';
}

static void text(char *out, const char *s) { snprintf(out, FIELD_MAX, "%s", s ? s : ""); }

static void format_record(const HfrCompareRecord *r, Fields *f)
{
    const HfrCompareStats *s = &r->stats;
    const double numbers[] = {s->rms_uv, s->max_uv, s->mean_depth, s->max_depth, s->mean_depth_pct,
                              s->max_depth_pct, s->layer_pct, s->rms_uv_no_layer, s->silhouette_pct,
                              s->fetches_mean, s->fetches_p99, s->fetches_max, r->kernel_ms};
    text(f->v[0], r->key);
    text(f->v[1], r->scene);
    text(f->v[2], r->map);
    snprintf(f->v[3], FIELD_MAX, "%g", r->angle_deg); /* as in the key */
    text(f->v[4], r->technique);
    text(f->v[5], r->steps);
    text(f->v[6], r->refine);
    snprintf(f->v[7], FIELD_MAX, "%d", r->width);
    snprintf(f->v[8], FIELD_MAX, "%d", r->height);
    snprintf(f->v[9], FIELD_MAX, "%d", r->texels_u);
    snprintf(f->v[10], FIELD_MAX, "%d", r->texels_v);
    snprintf(f->v[11], FIELD_MAX, "%ld", s->ref_pixels);
    for (int i = 0; i < 13; i++)
        number(f->v[12 + i], numbers[i]);
    text(f->v[25], r->device);
    text(f->v[26], r->tess);
    snprintf(f->v[27], FIELD_MAX, "%llu", r->triangles);
    number(f->v[28], r->device_mb);
    number(f->v[29], r->frame_ms);
}

/* Room for every field escaped (each char doubled or \u00XX) plus separators. */
static char *alloc_line(const Fields *f)
{
    size_t size = 8;
    for (int i = 0; i < COLUMN_COUNT; i++)
        size += 6 * strlen(f->v[i]) + strlen(columns[i].name) + 8;
    return malloc(size);
}

static char *append_csv_field(char *p, const char *s)
{
    if (!strpbrk(s, ",\"\r\n")) {
        size_t n = strlen(s);
        memcpy(p, s, n);
        return p + n;
    }
    *p++ = '"';
    for (; *s; s++) {
        if (*s == '"')
            *p++ = '"';
        *p++ = *s;
    }
    *p++ = '"';
    return p;
}

static HfrStatus fields_to_csv(const Fields *f, char **line, HfrError *err)
{
    char *p = *line = alloc_line(f);
    if (!p)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "compare: out of host memory");
    for (int i = 0; i < COLUMN_COUNT; i++) {
        if (i)
            *p++ = ',';
        p = append_csv_field(p, f->v[i]);
    }
    strcpy(p, "\n");
    return HFR_OK;
}

static char *append_json_string(char *p, const char *s)
{
    *p++ = '"';
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') {
            *p++ = '\\';
            *p++ = (char)c;
        } else if (c < 0x20) {
            p += sprintf(p, "\\u%04x", c);
        } else {
            *p++ = (char)c;
        }
    }
    *p++ = '"';
    return p;
}

/* A number column's text, or null when it is not a number (empty: non-finite). */
static char *append_json_number(char *p, const char *s)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    int ok = s[0] && *end == '\0' && isfinite(v) && !strpbrk(s, "xXnNiI");
    const char *out = ok ? s : "null";
    size_t n = strlen(out);
    memcpy(p, out, n);
    return p + n;
}

static HfrStatus fields_to_json(const Fields *f, char **line, HfrError *err)
{
    char *p = *line = alloc_line(f);
    if (!p)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "compare: out of host memory");
    *p++ = '{';
    for (int i = 0; i < COLUMN_COUNT; i++) {
        p += sprintf(p, "%s\"%s\":", i ? "," : "", columns[i].name);
        p = columns[i].is_string ? append_json_string(p, f->v[i]) : append_json_number(p, f->v[i]);
    }
    strcpy(p, "}\n");
    return HFR_OK;
}

static HfrStatus with_fields(const HfrCompareRecord *rec, char **line, int json, HfrError *err)
{
    Fields *f = malloc(sizeof *f);
    *line = NULL;
    if (!f)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "compare: out of host memory");
    format_record(rec, f);
    if (json)
        fields_to_json(f, line, err);
    else
        fields_to_csv(f, line, err);
    free(f);
    return err->status;
}

HfrStatus hfr_compare_results_csv_line(const HfrCompareRecord *rec, char **line, HfrError *err)
{
    return with_fields(rec, line, 0, err);
}

HfrStatus hfr_compare_results_json_line(const HfrCompareRecord *rec, char **line, HfrError *err)
{
    return with_fields(rec, line, 1, err);
}

/* Splits one CSV row (no newline) into fields, undoing the quoting; 0 when it does not have
 * exactly COLUMN_COUNT well-formed fields. */
static int parse_csv(const char *s, Fields *f)
{
    int col = 0;
    for (;;) {
        char *out = f->v[col], *end = out + FIELD_MAX - 1;
        if (*s == '"') {
            for (s++; !(*s == '"' && s[1] != '"'); s++) {
                if (!*s || out == end)
                    return 0;
                if (*s == '"')
                    s++; /* "" is one quote */
                *out++ = *s;
            }
            s++;
        } else {
            for (; *s && *s != ','; s++) {
                if (out == end || *s == '"')
                    return 0;
                *out++ = *s;
            }
        }
        *out = '\0';
        col++;
        if (*s == '\0')
            return col == COLUMN_COUNT;
        if (*s != ',' || col == COLUMN_COUNT)
            return 0;
        s++;
    }
}

HfrStatus hfr_compare_results_csv_to_json(const char *csv_row, char **line, HfrError *err)
{
    Fields *f = malloc(sizeof *f);
    *line = NULL;
    if (!f)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "compare: out of host memory");
    if (!parse_csv(csv_row, f))
        hfr_error_set(err, HFR_ERR_INPUT, "results.csv: malformed row: %.200s", csv_row);
    else
        fields_to_json(f, line, err);
    free(f);
    return err->status;
}

/* A file's complete lines (each NUL-terminated in place, newline dropped). */
typedef struct Lines {
    char *data;
    size_t complete;     /* bytes up to and including the last newline */
    char **line;
    size_t *offset;      /* where each line starts in the file */
    int count;
} Lines;

static void lines_free(Lines *l)
{
    free(l->data);
    free(l->line);
    free(l->offset);
    memset(l, 0, sizeof *l);
}

/* Reads path (missing: no lines) and splits it; a last line without its newline (a write cut
 * short by a kill) is not one of the lines. */
static HfrStatus lines_read(const char *path, Lines *l, HfrError *err)
{
    size_t size = 0;
    memset(l, 0, sizeof *l);
    if (!hfr_file_exists(path))
        return HFR_OK;
    if (hfr_file_read_all(path, &l->data, &size, err) != HFR_OK)
        return err->status;
    for (size_t i = 0; i < size; i++)
        if (l->data[i] == '\n')
            l->complete = i + 1, l->count++;
    l->line = malloc(((size_t)l->count + 1) * sizeof *l->line);
    l->offset = malloc(((size_t)l->count + 1) * sizeof *l->offset);
    if (!l->line || !l->offset)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "compare: out of host memory");
    size_t start = 0;
    for (int n = 0; n < l->count; n++) {
        char *nl = memchr(l->data + start, '\n', size - start);
        *nl = '\0';
        if (nl > l->data + start && nl[-1] == '\r')
            nl[-1] = '\0'; /* CRLF, as a spreadsheet or a Windows checkout saves it */
        l->line[n] = l->data + start;
        l->offset[n] = start;
        start = (size_t)(nl - l->data) + 1;
    }
    return HFR_OK;
}

/* Cuts the file to its first `bytes`: drops a torn line, never a finished one. */
static HfrStatus cut(const char *path, size_t bytes, HfrError *err)
{
    struct stat st;
    if (stat(path, &st) != 0 || (size_t)st.st_size == bytes)
        return HFR_OK;
    if (truncate(path, (off_t)bytes) != 0)
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot drop its torn last line: %s", path, strerror(errno));
    return HFR_OK;
}

static void paths(const char *dir, HfrCompareResults *r)
{
    snprintf(r->csv_path, sizeof r->csv_path, "%s/results.csv", dir);
    snprintf(r->jsonl_path, sizeof r->jsonl_path, "%s/results.jsonl", dir);
}

static HfrStatus check_header(const char *path, const Lines *l, HfrError *err)
{
    if (l->count > 0 && strcmp(l->line[0], hfr_compare_results_header()) != 0)
        return hfr_error_set(err, HFR_ERR_INPUT,
                             "%s: its columns differ from this version's (results schema 2: written by "
                             "another version? use another results folder)", path);
    return HFR_OK;
}

/* Nothing or a regular file: a link's target would be cut on resume and appended to, perhaps
 * outside the results folder, and anything else cannot hold results (issue 17). */
static HfrStatus check_regular(const char *path, HfrError *err)
{
    struct stat st;
    if (lstat(path, &st) != 0 || S_ISREG(st.st_mode))
        return HFR_OK;
    return hfr_error_set(err, HFR_ERR_IO, "%s: %s, not a regular file: hfr compare writes only regular files "
                         "in its results folder", path, S_ISLNK(st.st_mode) ? "a symbolic link"
                                                        : S_ISDIR(st.st_mode) ? "a folder" : "a special file");
}

static HfrStatus check_both(const HfrCompareResults *r, HfrError *err)
{
    if (check_regular(r->csv_path, err) != HFR_OK)
        return err->status;
    return check_regular(r->jsonl_path, err);
}

HfrStatus hfr_compare_results_check(const char *dir, HfrError *err)
{
    HfrCompareResults r;
    Lines l;
    paths(dir, &r);
    if (check_both(&r, err) != HFR_OK)
        return err->status;
    if (lines_read(r.csv_path, &l, err) == HFR_OK)
        check_header(r.csv_path, &l, err);
    lines_free(&l);
    return err->status;
}

static HfrStatus add_key(HfrCompareResults *r, const char *key, HfrError *err)
{
    if (r->key_count == r->key_cap) {
        int cap = r->key_cap ? 2 * r->key_cap : 64;
        char **keys = realloc(r->keys, (size_t)cap * sizeof *keys);
        if (!keys)
            return hfr_error_set(err, HFR_ERR_INTERNAL, "compare: out of host memory");
        r->keys = keys;
        r->key_cap = cap;
    }
    if (!(r->keys[r->key_count] = strdup(key)))
        return hfr_error_set(err, HFR_ERR_INTERNAL, "compare: out of host memory");
    r->key_count++;
    return HFR_OK;
}

static HfrStatus load_keys(HfrCompareResults *r, const Lines *csv, HfrError *err)
{
    Fields *f = malloc(sizeof *f);
    if (!f)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "compare: out of host memory");
    for (int i = 1; i < csv->count && err->status == HFR_OK; i++)
        if (!parse_csv(csv->line[i], f))
            hfr_error_set(err, HFR_ERR_INPUT, "%s: line %d: malformed row", r->csv_path, i + 1);
        else
            add_key(r, f->v[0], err);
    free(f);
    return err->status;
}

/* 1 when a JSONL line is the row with this config key. */
static int json_has_key(const char *line, const char *key)
{
    cJSON *root = cJSON_Parse(line);
    const cJSON *config = cJSON_GetObjectItemCaseSensitive(root, "config");
    int same = cJSON_IsString(config) && strcmp(config->valuestring, key) == 0;
    cJSON_Delete(root);
    return same;
}

/* Appends line through the descriptor (no stdio buffer to hold a torn tail and write it out
 * later), fsyncs, and on any failure cuts the file back to where it was: a row is in a file
 * whole or not at all (issue 17). *start, when asked, is where the line began. */
static HfrStatus write_line_at(FILE *f, const char *path, const char *line, off_t *start, HfrError *err)
{
    int fd = fileno(f);
    off_t at = lseek(fd, 0, SEEK_END);
    size_t size = strlen(line), done = 0;
    int e = at < 0 ? errno : 0;
    while (!e && done < size) {
        ssize_t n = write(fd, line + done, size - done);
        if (n < 0 && errno != EINTR)
            e = errno;
        else if (n > 0)
            done += (size_t)n;
    }
    if (!e && fsync(fd) != 0)
        e = errno;
    if (e) {
        if (at >= 0 && ftruncate(fd, at) == 0)
            fsync(fd);
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot append: %s", path, strerror(e));
    }
    if (start)
        *start = at;
    return HFR_OK;
}

static HfrStatus write_line(FILE *f, const char *path, const char *line, HfrError *err)
{
    return write_line_at(f, path, line, NULL, err);
}

/* The JSONL keeps the rows of the CSV in the same order. After a kill it can hold fewer (the
 * CSV row is written first) or a line that is not the CSV's: cut it after the longest prefix
 * that agrees, and append the CSV's remaining rows converted to JSON. */
static HfrStatus sync_jsonl(HfrCompareResults *r, const Lines *csv, HfrError *err)
{
    Lines js;
    int k = 0;
    if (lines_read(r->jsonl_path, &js, err) == HFR_OK) {
        while (k < js.count && k < r->key_count && json_has_key(js.line[k], r->keys[k]))
            k++;
        cut(r->jsonl_path, k < js.count ? js.offset[k] : js.complete, err);
    }
    lines_free(&js);
    if (err->status == HFR_OK && !(r->jsonl = fopen(r->jsonl_path, "a")))
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot open: %s", r->jsonl_path, strerror(errno));
    for (int i = k; i < r->key_count && err->status == HFR_OK; i++) {
        char *line;
        if (hfr_compare_results_csv_to_json(csv->line[i + 1], &line, err) == HFR_OK)
            write_line(r->jsonl, r->jsonl_path, line, err);
        free(line);
    }
    return err->status;
}

static HfrStatus open_csv(HfrCompareResults *r, int is_new, HfrError *err)
{
    if (!(r->csv = fopen(r->csv_path, "a")))
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot open: %s", r->csv_path, strerror(errno));
    if (!is_new)
        return HFR_OK;
    char header[1100];
    snprintf(header, sizeof header, "%s\n", hfr_compare_results_header());
    return write_line(r->csv, r->csv_path, header, err);
}

HfrStatus hfr_compare_results_open(const char *dir, HfrCompareResults *r, HfrError *err)
{
    Lines csv = {0};
    memset(r, 0, sizeof *r);
    paths(dir, r);
    if (check_both(r, err) == HFR_OK && lines_read(r->csv_path, &csv, err) == HFR_OK && check_header(r->csv_path, &csv, err) == HFR_OK &&
        cut(r->csv_path, csv.complete, err) == HFR_OK && load_keys(r, &csv, err) == HFR_OK &&
        open_csv(r, csv.count == 0, err) == HFR_OK)
        sync_jsonl(r, &csv, err);
    lines_free(&csv);
    if (err->status != HFR_OK)
        hfr_compare_results_close(r);
    return err->status;
}

int hfr_compare_results_has(const HfrCompareResults *r, const char *key)
{
    for (int i = 0; i < r->key_count; i++)
        if (strcmp(r->keys[i], key) == 0)
            return 1;
    return 0;
}

HfrStatus hfr_compare_results_append(HfrCompareResults *r, const HfrCompareRecord *rec, HfrError *err)
{
    char *csv = NULL, *json = NULL;
    off_t csv_start = -1;
    if (hfr_compare_results_csv_line(rec, &csv, err) == HFR_OK &&
        hfr_compare_results_json_line(rec, &json, err) == HFR_OK &&
        write_line_at(r->csv, r->csv_path, csv, &csv_start, err) == HFR_OK &&
        write_line(r->jsonl, r->jsonl_path, json, err) == HFR_OK)
        add_key(r, rec->key, err);
    /* the JSONL failed: the CSV's row goes too, so the two agree and a rerun redoes the row */
    if (err->status != HFR_OK && csv_start >= 0 && ftruncate(fileno(r->csv), csv_start) == 0)
        fsync(fileno(r->csv));
    free(csv);
    free(json);
    return err->status;
}

void hfr_compare_results_close(HfrCompareResults *r)
{
    if (r->csv)
        fclose(r->csv);
    if (r->jsonl)
        fclose(r->jsonl);
    for (int i = 0; i < r->key_count; i++)
        free(r->keys[i]);
    free(r->keys);
    r->csv = r->jsonl = NULL;
    r->keys = NULL;
    r->key_count = r->key_cap = 0;
}
