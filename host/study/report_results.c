/* results.csv into rows: an in-place RFC 4180 reader, then the typed columns the report uses. */
#include "study/report_results.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/file_util.h"

/* The columns the report computes with; the others are shown as they are. */
static const char *const required[] = {
    "config", "scene", "map", "angle_deg", "technique", "steps", "refine", "width", "height",
    "rms_uv_texels", "max_uv_texels", "layer_error_pct", "fetches_mean", "device"};
enum { COL_CONFIG, COL_SCENE, COL_MAP, COL_ANGLE, COL_TECHNIQUE, COL_STEPS, COL_REFINE, COL_WIDTH,
       COL_HEIGHT, COL_RMS, COL_MAX, COL_LAYER, COL_FETCHES, COL_DEVICE, COL_REQUIRED };

enum { FIELD_MORE, FIELD_LAST, FIELD_TORN, FIELD_BAD, FIELD_NOMEM };

/* Unquoting only ever shortens text, so fields are rewritten in place: w never passes r. */
typedef struct Cursor {
    char *r, *w, *end;
    int line;
} Cursor;

typedef struct Vec {
    char **items;
    int count, cap;
} Vec;

static int push(Vec *v, char *item)
{
    if (v->count == v->cap) {
        int cap = v->cap ? 2 * v->cap : 64;
        char **items = realloc(v->items, (size_t)cap * sizeof *items);
        if (!items)
            return 0;
        v->items = items;
        v->cap = cap;
    }
    v->items[v->count++] = item;
    return 1;
}

/* After a field: ',' (more follow), a newline (end of record), or the end of the text (torn). */
static int end_field(Cursor *c)
{
    if (c->r >= c->end)
        return FIELD_TORN;
    char ch = *c->r++;
    int kind = FIELD_MORE;
    if (ch == '\r' && c->r < c->end && *c->r == '\n')
        ch = *c->r++;
    if (ch == '\n')
        kind = FIELD_LAST;
    else if (ch != ',')
        return FIELD_BAD; /* text after a closing quote */
    *c->w++ = '\0';
    c->line += kind == FIELD_LAST;
    return kind;
}

static int is_record_end(const Cursor *c)
{
    return *c->r == '\n' || (*c->r == '\r' && c->r + 1 < c->end && c->r[1] == '\n');
}

static int read_field(Cursor *c, char **field)
{
    *field = c->w;
    if (c->r < c->end && *c->r == '"') {
        c->r++;
        for (;;) {
            if (c->r >= c->end)
                return FIELD_TORN; /* the file ends inside quotes */
            char ch = *c->r++;
            if (ch == '"' && (c->r >= c->end || *c->r != '"'))
                break;
            if (ch == '"')
                c->r++; /* "" is one quote */
            c->line += ch == '\n';
            *c->w++ = ch;
        }
    } else {
        while (c->r < c->end && *c->r != ',' && !is_record_end(c))
            *c->w++ = *c->r++;
    }
    return end_field(c);
}

/* Appends one record's fields to cells; returns FIELD_LAST for a complete record. */
static int read_record(Cursor *c, Vec *cells)
{
    for (;;) {
        char *field;
        int kind = read_field(c, &field);
        if (kind == FIELD_TORN || kind == FIELD_BAD)
            return kind;
        if (!push(cells, field))
            return FIELD_NOMEM;
        if (kind == FIELD_LAST)
            return kind;
    }
}

static HfrStatus record_error(int kind, const char *name, int line, HfrError *err)
{
    if (kind == FIELD_NOMEM)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: out of host memory", name);
    return hfr_error_set(err, HFR_ERR_INPUT, "%s:%d: text after a closing quote (not RFC 4180 CSV)",
                         name, line);
}

static HfrStatus read_header(Cursor *c, const char *name, HfrReportResults *out, HfrError *err)
{
    Vec header = {0};
    int kind = read_record(c, &header);
    if (kind == FIELD_TORN) {
        free(header.items);
        return hfr_error_set(err, HFR_ERR_INPUT, "%s: no complete header line", name);
    }
    if (kind != FIELD_LAST) {
        free(header.items);
        return record_error(kind, name, c->line + 1, err);
    }
    out->columns = header.items;
    out->column_count = header.count;
    return HFR_OK;
}

/* Reads every complete record after the header into cells, one line number per row. */
static HfrStatus read_rows(Cursor *c, const char *name, HfrReportResults *out, Vec *cells,
                           int **lines, HfrError *err)
{
    int cap = 0;
    while (c->r < c->end) {
        int start = cells->count, line = c->line + 1;
        int kind = read_record(c, cells);
        if (kind == FIELD_TORN) {
            out->torn_dropped = 1;
            cells->count = start;
            break;
        }
        if (kind != FIELD_LAST)
            return record_error(kind, name, line, err);
        int got = cells->count - start;
        if (got == 1 && cells->items[start][0] == '\0') {
            cells->count = start; /* a blank line */
            continue;
        }
        if (got != out->column_count)
            return hfr_error_set(err, HFR_ERR_INPUT, "%s:%d: %d fields, the header has %d", name,
                                 line, got, out->column_count);
        if (out->row_count == cap) {
            cap = cap ? 2 * cap : 64;
            int *grown = realloc(*lines, (size_t)cap * sizeof *grown);
            if (!grown)
                return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: out of host memory", name);
            *lines = grown;
        }
        (*lines)[out->row_count++] = line;
    }
    return HFR_OK;
}

int hfr_report_results_column(const HfrReportResults *r, const char *name)
{
    for (int i = 0; i < r->column_count; i++)
        if (strcmp(r->columns[i], name) == 0)
            return i;
    return -1;
}

/* Empty is NaN (not measured); anything else must be a whole number literal. */
static int parse_number(const char *s, double *v)
{
    if (!*s) {
        *v = NAN;
        return 1;
    }
    char *end;
    *v = strtod(s, &end);
    while (*end == ' ')
        end++;
    return end != s && *end == '\0';
}

static HfrStatus number(const HfrReportRow *row, const int *col, int which, const char *name,
                        double *v, HfrError *err)
{
    const char *s = row->fields[col[which]];
    if (parse_number(s, v))
        return HFR_OK;
    return hfr_error_set(err, HFR_ERR_INPUT, "%s:%d: column %s: \"%.64s\" is not a number", name,
                         row->line, required[which], s);
}

static HfrStatus type_row(HfrReportRow *row, const int *col, const char *name, HfrError *err)
{
    char **f = row->fields;
    row->config = f[col[COL_CONFIG]];
    row->scene = f[col[COL_SCENE]];
    row->map = f[col[COL_MAP]];
    row->angle = f[col[COL_ANGLE]];
    row->technique = f[col[COL_TECHNIQUE]];
    row->steps = f[col[COL_STEPS]];
    row->refine = f[col[COL_REFINE]];
    row->device = f[col[COL_DEVICE]];
    double w = 0, h = 0;
    if (number(row, col, COL_ANGLE, name, &row->angle_deg, err) != HFR_OK ||
        number(row, col, COL_WIDTH, name, &w, err) != HFR_OK ||
        number(row, col, COL_HEIGHT, name, &h, err) != HFR_OK ||
        number(row, col, COL_RMS, name, &row->rms_uv, err) != HFR_OK ||
        number(row, col, COL_MAX, name, &row->max_uv, err) != HFR_OK ||
        number(row, col, COL_LAYER, name, &row->layer_pct, err) != HFR_OK ||
        number(row, col, COL_FETCHES, name, &row->fetches_mean, err) != HFR_OK)
        return err->status;
    row->width = w >= 0 && w < 1e6 ? (int)w : 0;
    row->height = h >= 0 && h < 1e6 ? (int)h : 0;
    snprintf(row->size, sizeof row->size, "%dx%d", row->width, row->height);
    return HFR_OK;
}

static HfrStatus type_rows(HfrReportResults *r, const int *lines, const char *name, HfrError *err)
{
    int col[COL_REQUIRED];
    for (int i = 0; i < COL_REQUIRED; i++)
        if ((col[i] = hfr_report_results_column(r, required[i])) < 0)
            return hfr_error_set(err, HFR_ERR_INPUT, "%s: missing column \"%s\" (see docs/compare.md)",
                                 name, required[i]);
    if (r->row_count && !(r->rows = calloc((size_t)r->row_count, sizeof *r->rows)))
        return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: out of host memory", name);
    for (int i = 0; i < r->row_count; i++) {
        r->rows[i].fields = r->cells + (size_t)i * (size_t)r->column_count;
        r->rows[i].line = lines[i];
        if (type_row(&r->rows[i], col, name, err) != HFR_OK)
            return err->status;
    }
    return HFR_OK;
}

HfrStatus hfr_report_results_parse(const char *text, size_t size, const char *name,
                                   HfrReportResults *out, HfrError *err)
{
    memset(out, 0, sizeof *out);
    if (!(out->storage = malloc(size + 1)))
        return hfr_error_set(err, HFR_ERR_INTERNAL, "%s: out of host memory", name);
    memcpy(out->storage, text, size);
    Cursor c = {out->storage, out->storage, out->storage + size, 0};
    if (size >= 3 && memcmp(c.r, "\xEF\xBB\xBF", 3) == 0)
        c.r += 3; /* a UTF-8 byte-order mark from a spreadsheet */
    Vec cells = {0};
    int *lines = NULL;
    if (read_header(&c, name, out, err) == HFR_OK && read_rows(&c, name, out, &cells, &lines, err) == HFR_OK) {
        out->cells = cells.items;
        cells.items = NULL;
        type_rows(out, lines, name, err);
    }
    free(cells.items);
    free(lines);
    if (err->status != HFR_OK)
        hfr_report_results_free(out);
    return err->status;
}

HfrStatus hfr_report_results_load(const char *path, HfrReportResults *out, HfrError *err)
{
    char *text = NULL;
    size_t size = 0;
    memset(out, 0, sizeof *out);
    if (hfr_file_read_all(path, &text, &size, err) != HFR_OK)
        return err->status;
    hfr_report_results_parse(text, size, path, out, err);
    free(text);
    return err->status;
}

void hfr_report_results_free(HfrReportResults *r)
{
    free(r->rows);
    free(r->cells);
    free(r->columns);
    free(r->storage);
    memset(r, 0, sizeof *r);
}
