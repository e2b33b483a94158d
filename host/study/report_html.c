/* The report page: configuration, summary per map, plots, worst cases, grids, all rows.
 * Every text that comes from the results is escaped; images are embedded, so the page has no
 * reference outside itself. The page carries no date, so the same folder gives the same page. */
#include "study/report_html.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/file_util.h"
#include "io/image_io.h"
#include "study/compare_images.h"
#include "study/report_embed.h"
#include "study/report_summary.h"
#include "study/report_table.h"
#include "version.h"

#define PATH_SIZE 4096

static const char *style =
    "body{font-family:sans-serif;margin:1.5em auto;max-width:80em;padding:0 1em;color:#222}\n"
    "h1{margin-bottom:0.2em}h2{border-bottom:1px solid #ccc;margin-top:2em}\n"
    "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
    "th,td{border:1px solid #ccc;padding:0.2em 0.5em;text-align:left;vertical-align:top}\n"
    "th{background:#f0f0f0}td.n{text-align:right;font-variant-numeric:tabular-nums}\n"
    "tr.all td{background:#f7f7ff;font-weight:bold}\n"
    "figure{display:inline-block;margin:0.5em 1em 0.5em 0;vertical-align:top}\n"
    "figure img{max-width:100%;height:auto;border:1px solid #ddd;image-rendering:pixelated}\n"
    "figure.plot img{image-rendering:auto}figcaption{font-size:0.85em;color:#444}\n"
    ".absent{color:#a40}code{background:#f4f4f4;padding:0 0.2em}nav a{margin-right:1em}\n";

static void note(HfrReportNotes *notes, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void note(HfrReportNotes *notes, const char *fmt, ...)
{
    if (notes->count >= HFR_REPORT_MAX_NOTES)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(notes->lines[notes->count++], sizeof notes->lines[0], fmt, ap);
    va_end(ap);
}

static HfrStatus join(char *out, const char *dir, const char *sub, const char *name, HfrError *err)
{
    int n = snprintf(out, PATH_SIZE, "%s/%s%s%s", dir, sub, *name ? "/" : "", name);
    if (n < 0 || n >= PATH_SIZE)
        return hfr_error_set(err, HFR_ERR_IO, "%s/%s: path too long", dir, sub);
    return HFR_OK;
}


static void cell_number(HfrReportText *t, const char *fmt, double v)
{
    char text[64];
    if (isfinite(v))
        snprintf(text, sizeof text, fmt, v);
    else
        snprintf(text, sizeof text, "%s", "");
    hfr_report_text_cell(t, text);
}

static void header_cells(HfrReportText *t, const char *const *names, int count)
{
    hfr_report_text_append(t, "<tr>");
    for (int i = 0; i < count; i++) {
        hfr_report_text_append(t, "<th>");
        hfr_report_text_escape(t, names[i]);
        hfr_report_text_append(t, "</th>");
    }
    hfr_report_text_append(t, "</tr>\n");
}

/* ---- configuration ---- */

static HfrStatus config_row(HfrReportText *t, const HfrReportResults *r, const char *title,
                            HfrReportKey key, const char *unit, HfrError *err)
{
    HfrReportValues v;
    if (hfr_report_summary_distinct(r, key, &v, err) != HFR_OK)
        return err->status;
    hfr_report_text_append(t, "<tr><th>");
    hfr_report_text_escape(t, title);
    hfr_report_text_append(t, "</th><td>");
    for (int i = 0; i < v.count; i++) {
        hfr_report_text_append(t, i ? ", " : "");
        hfr_report_text_append(t, "<code>");
        hfr_report_text_escape(t, v.items[i]);
        hfr_report_text_append(t, "</code>");
    }
    hfr_report_text_append(t, v.count ? unit : "&mdash;");
    hfr_report_text_append(t, "</td></tr>\n");
    hfr_report_summary_values_free(&v);
    return HFR_OK;
}

/* "sine (256 x 256 texels)": the map's size is what the errors are measured in. */
static HfrStatus config_maps(HfrReportText *t, const HfrReportResults *r, HfrError *err)
{
    int cu = hfr_report_results_column(r, "texels_u"), cv = hfr_report_results_column(r, "texels_v");
    HfrReportValues maps;
    if (hfr_report_summary_distinct(r, HFR_REPORT_MAP, &maps, err) != HFR_OK)
        return err->status;
    hfr_report_text_append(t, "<tr><th>height maps</th><td>");
    for (int m = 0; m < maps.count; m++) {
        hfr_report_text_append(t, m ? ", <code>" : "<code>");
        hfr_report_text_escape(t, maps.items[m]);
        hfr_report_text_append(t, "</code>");
        for (int i = 0; i < r->row_count && cu >= 0 && cv >= 0; i++)
            if (strcmp(r->rows[i].map, maps.items[m]) == 0) {
                hfr_report_text_append(t, " (");
                hfr_report_text_escape(t, r->rows[i].fields[cu]);
                hfr_report_text_append(t, " &times; ");
                hfr_report_text_escape(t, r->rows[i].fields[cv]);
                hfr_report_text_append(t, " texels)");
                break;
            }
    }
    hfr_report_text_append(t, "</td></tr>\n");
    hfr_report_summary_values_free(&maps);
    return HFR_OK;
}

static HfrStatus section_config(HfrReportText *t, const HfrReportResults *r, HfrError *err)
{
    hfr_report_text_append(t, "<h2 id=\"configuration\">Configuration</h2>\n<table>\n");
    if (config_row(t, r, "scenes", HFR_REPORT_SCENE, "", err) != HFR_OK || config_maps(t, r, err) != HFR_OK ||
        config_row(t, r, "view angles", HFR_REPORT_ANGLE, " degrees above the surface", err) != HFR_OK ||
        config_row(t, r, "techniques", HFR_REPORT_TECHNIQUE, "", err) != HFR_OK ||
        config_row(t, r, "linear steps", HFR_REPORT_STEPS, "", err) != HFR_OK ||
        config_row(t, r, "refinement", HFR_REPORT_REFINE, "", err) != HFR_OK ||
        config_row(t, r, "image size", HFR_REPORT_SIZE, " pixels", err) != HFR_OK ||
        config_row(t, r, "device", HFR_REPORT_DEVICE, "", err) != HFR_OK)
        return err->status;
    hfr_report_text_appendf(t, "<tr><th>configurations</th><td>%d rows%s</td></tr>\n</table>\n",
                            r->row_count, r->torn_dropped ? " (a torn last line was ignored)" : "");
    return HFR_OK;
}

/* ---- summary ---- */

static const char *const summary_columns[] = {
    "view angle (deg)", "technique", "cheapest under 0.5 texel RMS", "fetches / pixel (mean)",
    "RMS uv error (texels)", "max uv error (texels)", "layer errors (%)", "most accurate",
    "RMS uv error (texels)", "fetches / pixel (mean)"};

static void summary_row(HfrReportText *t, const HfrReportResults *r, const HfrReportView *view)
{
    char label[256];
    int cheap = hfr_report_summary_cheapest(r, view, HFR_REPORT_GOOD_RMS_TEXELS);
    int best = hfr_report_summary_most_accurate(r, view);
    if (best < 0)
        return; /* this technique was not run for this view */
    hfr_report_text_append(t, view->technique ? "<tr>" : "<tr class=\"all\">");
    hfr_report_text_cell(t, view->angle);
    hfr_report_text_cell(t, view->technique ? view->technique : "any");
    if (cheap >= 0) {
        const HfrReportRow *c = &r->rows[cheap];
        hfr_report_summary_label(c, label, sizeof label);
        hfr_report_text_cell(t, label);
        cell_number(t, "%.1f", c->fetches_mean);
        cell_number(t, "%.3f", c->rms_uv);
        cell_number(t, "%.2f", c->max_uv);
        cell_number(t, "%.2f", c->layer_pct);
    } else {
        hfr_report_text_append(t, "<td colspan=\"5\" class=\"absent\">none under 0.5 texel</td>");
    }
    const HfrReportRow *b = &r->rows[best];
    hfr_report_summary_label(b, label, sizeof label);
    hfr_report_text_cell(t, label);
    cell_number(t, "%.3f", b->rms_uv);
    cell_number(t, "%.1f", b->fetches_mean);
    hfr_report_text_append(t, "</tr>\n");
}

/* One table per (scene, map): per angle, the best over all techniques, then each technique's. */
static void summary_table(HfrReportText *t, const HfrReportResults *r, const char *scene, const char *map,
                          const HfrReportValues *angles, const HfrReportValues *techniques)
{
    hfr_report_text_append(t, "<h3>");
    hfr_report_text_escape(t, scene);
    hfr_report_text_append(t, " &mdash; map <code>");
    hfr_report_text_escape(t, map);
    hfr_report_text_append(t, "</code></h3>\n<table>\n");
    header_cells(t, summary_columns, (int)(sizeof summary_columns / sizeof summary_columns[0]));
    for (int a = 0; a < angles->count; a++) {
        HfrReportView view = {scene, map, angles->items[a], NULL};
        summary_row(t, r, &view);
        for (int k = 0; k < techniques->count; k++) {
            view.technique = techniques->items[k];
            if (strcmp(view.technique, "exact") != 0)
                summary_row(t, r, &view);
        }
    }
    hfr_report_text_append(t, "</table>\n");
}

static int has_rows(const HfrReportResults *r, const char *scene, const char *map)
{
    const HfrReportView view = {scene, map, NULL, NULL};
    for (int i = 0; i < r->row_count; i++)
        if (hfr_report_summary_matches(&r->rows[i], &view))
            return 1;
    return 0;
}

static HfrStatus section_summary(HfrReportText *t, const HfrReportResults *r, HfrError *err)
{
    HfrReportValues scenes = {0}, maps = {0}, angles = {0}, techniques = {0};
    if (hfr_report_summary_distinct(r, HFR_REPORT_SCENE, &scenes, err) == HFR_OK &&
        hfr_report_summary_distinct(r, HFR_REPORT_MAP, &maps, err) == HFR_OK &&
        hfr_report_summary_distinct(r, HFR_REPORT_ANGLE, &angles, err) == HFR_OK &&
        hfr_report_summary_distinct(r, HFR_REPORT_TECHNIQUE, &techniques, err) == HFR_OK) {
        hfr_report_text_append(t, "<h2 id=\"summary\">Summary</h2>\n<p>Per view, the configuration "
                                  "with the fewest mean height fetches per pixel whose RMS hit-uv "
                                  "error is under 0.5 texel, and the most accurate one. Errors are "
                                  "in texels of the height map; the exact reference is left out.</p>\n");
        for (int s = 0; s < scenes.count; s++)
            for (int m = 0; m < maps.count; m++)
                if (has_rows(r, scenes.items[s], maps.items[m]))
                    summary_table(t, r, scenes.items[s], maps.items[m], &angles, &techniques);
    }
    hfr_report_summary_values_free(&scenes);
    hfr_report_summary_values_free(&maps);
    hfr_report_summary_values_free(&angles);
    hfr_report_summary_values_free(&techniques);
    return err->status;
}

/* ---- images ---- */

/* A figure holding the PNG at path; a file that is not a PNG is skipped with a note.
 * zoom_to > 0: shown at the whole multiple of its width nearest below zoom_to pixels, pixels
 * kept square (CSS pixelated): the heat maps are as small as the frames (160 x 120), and the
 * file is embedded as compare wrote it rather than scaled here, so the page stays small and
 * holds the exact pixels. */
static void figure(HfrReportText *t, const char *path, const char *caption, const char *cls,
                   int zoom_to, HfrReportNotes *notes)
{
    HfrReportText img = {0};
    HfrError img_err;
    int width = 0;
    hfr_error_clear(&img_err);
    if (hfr_report_embed_png(&img, path, &width, &img_err) != HFR_OK) {
        note(notes, "skipped %s", img_err.message);
    } else {
        hfr_report_text_appendf(t, "<figure class=\"%s\"><img alt=\"", cls);
        hfr_report_text_escape(t, caption);
        if (zoom_to > 0 && width > 0)
            hfr_report_text_appendf(t, "\" width=\"%d", width * (zoom_to / width > 1 ? (zoom_to + width / 2) / width : 1));
        hfr_report_text_append(t, "\" src=\"");
        hfr_report_text_append_n(t, img.data ? img.data : "", img.len);
        hfr_report_text_append(t, "\"><figcaption>");
        hfr_report_text_escape(t, caption);
        hfr_report_text_append(t, "</figcaption></figure>\n");
    }
    t->failed |= img.failed;
    hfr_report_text_free(&img);
}

/* Every PNG of dir/sub; returns how many there were (0: the caller explains the absence). */
static HfrStatus folder_figures(HfrReportText *t, const char *dir, const char *sub, const char *cls,
                                int *count, HfrReportNotes *notes, HfrError *err)
{
    char folder[PATH_SIZE], path[PATH_SIZE];
    HfrReportFiles files;
    if (join(folder, dir, sub, "", err) != HFR_OK || hfr_report_embed_list(folder, &files, err) != HFR_OK)
        return err->status;
    for (int i = 0; i < files.count && err->status == HFR_OK; i++)
        if (join(path, dir, sub, files.names[i], err) == HFR_OK)
            figure(t, path, files.names[i], cls, 0, notes);
    *count = files.count;
    hfr_report_embed_list_free(&files);
    return err->status;
}

static HfrStatus section_plots(HfrReportText *t, const char *dir, HfrReportNotes *notes, HfrError *err)
{
    int count = 0;
    hfr_report_text_append(t, "<h2 id=\"plots\">Plots</h2>\n");
    if (folder_figures(t, dir, "plots", "plot", &count, notes, err) != HFR_OK || count)
        return err->status;
    hfr_report_text_append(t, "<p class=\"absent\">No plots: <code>");
    hfr_report_text_escape(t, dir);
    hfr_report_text_append(t, "/plots/</code> holds no PNG. Make them with <code>/usr/bin/python3 "
                              "bench/accuracy/plot.py ");
    hfr_report_text_escape(t, dir);
    hfr_report_text_append(t, "</code> and run <code>hfr report</code> again.</p>\n");
    note(notes, "no plots in %.900s/plots/: make them with /usr/bin/python3 bench/accuracy/plot.py %.900s",
         dir, dir);
    return HFR_OK;
}

static HfrStatus section_grids(HfrReportText *t, const char *dir, HfrReportNotes *notes, HfrError *err)
{
    int count = 0;
    hfr_report_text_append(t, "<h2 id=\"grids\">Technique grids</h2>\n");
    if (folder_figures(t, dir, "grids", "grid", &count, notes, err) != HFR_OK || count)
        return err->status;
    hfr_report_text_append(t, "<p class=\"absent\">No technique grids in <code>");
    hfr_report_text_escape(t, dir);
    hfr_report_text_append(t, "/grids/</code> (make one with <code>hfr grid SCENE -o ");
    hfr_report_text_escape(t, dir);
    hfr_report_text_append(t, "/grids/NAME.png</code>).</p>\n");
    return HFR_OK;
}

#define HEAT_WIDTH 640 /* pixels across a worst case's images are zoomed to (nearest) */

/* What the heat map's colour bar shows: its top is max(1, p99 of the error), so values above
 * it saturate; the p99 is in the EXR beside the PNG (hfr.p99Texels; folders from before issue
 * 19 lack it), the true max in the row. */
static void heat_caption(const char *exr_path, const HfrReportRow *row, char *out, size_t size)
{
    HfrExrImage exr;
    HfrError exr_err;
    const char *p99_text = NULL;
    char *end = NULL;
    double p99 = NAN;
    int parsed = 0;
    hfr_error_clear(&exr_err);
    int have = hfr_file_exists(exr_path) && hfr_exr_read(exr_path, &exr, &exr_err) == HFR_OK;
    if (have && (p99_text = hfr_exr_attr(&exr, "hfr.p99Texels")) != NULL) {
        p99 = strtod(p99_text, &end);
        parsed = end != p99_text && *end == '\0'; /* read before the attribute is freed */
    }
    if (have)
        hfr_exr_free(&exr);
    if (!isfinite(p99) || !parsed)
        snprintf(out, size, "uv error (texels); colour bar clipped at max(1, p99) (p99 not recorded); "
                            "max = %.3g", row->max_uv);
    else if (p99 >= 1.0)
        snprintf(out, size, "uv error (texels); colour bar clipped at p99 = %.3g; max = %.3g", p99, row->max_uv);
    else
        snprintf(out, size, "uv error (texels); colour bar clipped at 1 (p99 = %.3g is under it); max = %.3g",
                 p99, row->max_uv);
}

/* One worst case: its numbers, and its heat map, layer mask and render where compare --images
 * wrote them. */
static HfrStatus worst_case(HfrReportText *t, const char *dir, const HfrReportRow *row,
                            HfrReportNotes *notes, HfrError *err)
{
    static const char *const kinds[] = {"error", "layer", "render"};
    char slug[PATH_SIZE / 2], name[PATH_SIZE], path[PATH_SIZE], label[256], caption[512];
    int shown = 0;
    hfr_compare_images_slug(row->config, slug, sizeof slug); /* the name compare gave them */
    hfr_report_summary_label(row, label, sizeof label);
    hfr_report_text_append(t, "<h3>");
    hfr_report_text_escape(t, label);
    hfr_report_text_append(t, " &mdash; ");
    hfr_report_text_escape(t, row->scene);
    hfr_report_text_append(t, ", map <code>");
    hfr_report_text_escape(t, row->map);
    hfr_report_text_append(t, "</code>, ");
    hfr_report_text_escape(t, row->angle);
    hfr_report_text_appendf(t, "&deg;</h3>\n<p>max uv error %.3g texels, RMS %.3g texels, "
                               "layer errors %.2f %%; config <code>", row->max_uv, row->rms_uv,
                            row->layer_pct);
    hfr_report_text_escape(t, row->config);
    hfr_report_text_append(t, "</code></p>\n");
    for (int k = 0; k < 3; k++) {
        snprintf(name, sizeof name, "%s_%s.png", slug, kinds[k]);
        if (join(path, dir, "images", name, err) != HFR_OK)
            return err->status;
        if (!hfr_file_exists(path))
            continue;
        if (k == 0) {
            snprintf(name, sizeof name, "%s_error.exr", slug);
            if (join(caption, dir, "images", name, err) != HFR_OK)
                return err->status;
            heat_caption(caption, row, caption, sizeof caption);
        }
        figure(t, path, k == 0 ? caption : k == 1 ? "layer errors (white: off by more than 1 texel)" : "render",
               "case", HEAT_WIDTH, notes);
        shown++;
    }
    if (!shown)
        hfr_report_text_append(t, "<p class=\"absent\">No images for this configuration (run "
                                  "<code>hfr compare</code> with <code>--images</code>).</p>\n");
    return HFR_OK;
}

static HfrStatus section_worst(HfrReportText *t, const char *dir, const HfrReportResults *r,
                               HfrReportNotes *notes, HfrError *err)
{
    int rows[HFR_REPORT_WORST];
    int count = hfr_report_summary_worst(r, rows, HFR_REPORT_WORST);
    hfr_report_text_appendf(t, "<h2 id=\"worst\">Worst cases</h2>\n<p>The %d configurations with "
                               "the largest max uv error, with their error heat maps.</p>\n", count);
    for (int i = 0; i < count && err->status == HFR_OK; i++)
        worst_case(t, dir, &r->rows[rows[i]], notes, err);
    return err->status;
}

static void page_head(HfrReportText *t, const char *dir, const HfrReportResults *r)
{
    hfr_report_text_append(t, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                              "<title>hfr accuracy report: ");
    hfr_report_text_escape(t, dir);
    hfr_report_text_appendf(t, "</title>\n<style>\n%s%s</style>\n</head>\n<body>\n"
                               "<h1>hfr accuracy report</h1>\n<p>Results folder <code>", style,
                            hfr_report_table_style);
    hfr_report_text_escape(t, dir);
    hfr_report_text_appendf(t, "</code>: %d configurations, measured against the exact reference "
                               "(report by hfr %s).</p>\n<nav><a href=\"#configuration\">Configuration</a>"
                               "<a href=\"#summary\">Summary</a><a href=\"#plots\">Plots</a>"
                               "<a href=\"#worst\">Worst cases</a><a href=\"#grids\">Technique grids</a>"
                               "<a href=\"#results\">All results</a></nav>\n",
                            r->row_count, HFR_VERSION);
}

HfrStatus hfr_report_html_build(const char *dir, const HfrReportResults *r, HfrReportText *page,
                                HfrReportNotes *notes, HfrError *err)
{
    page_head(page, dir, r);
    if (section_config(page, r, err) != HFR_OK || section_summary(page, r, err) != HFR_OK ||
        section_plots(page, dir, notes, err) != HFR_OK || section_worst(page, dir, r, notes, err) != HFR_OK ||
        section_grids(page, dir, notes, err) != HFR_OK)
        return err->status;
    hfr_report_table_results(page, r);
    hfr_report_text_append(page, "</body>\n</html>\n");
    if (page->failed)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "report: out of host memory");
    return HFR_OK;
}
