/* hfr report RESULTS_DIR [-o report.html]: the results of `hfr compare` as one offline page.
 * It embeds what exists (plots from bench/accuracy/plot.py, grids, heat maps) and stays
 * independent of Python: absent plots are said in the page and in a note on stderr. */
#include <stdio.h>
#include <string.h>

#include "base/cli_options.h"
#include "cmd/commands.h"
#include "base/path_print.h"
#include "base/file_util.h"
#include "study/report_html.h"
#include "study/report_results.h"
#include "study/report_text.h"

enum { OPT_OUTPUT = 1, OPT_QUIET };

static const HfrCliOption report_options[] = {
    {"output", 'o', "FILE", "the HTML page to write; missing folders are made",
     "RESULTS_DIR/report.html", OPT_OUTPUT},
    {"quiet", 'q', NULL, "no notes on stderr (absent plots, a torn last row)", NULL, OPT_QUIET},
};

const HfrCliCommand hfr_cli_report = {
    "report", "RESULTS_DIR",
    "Writes one self-contained HTML page from RESULTS_DIR/results.csv (hfr compare), with the\n"
    "PNGs of RESULTS_DIR/plots/ (bench/accuracy/plot.py), grids/ and images/ embedded.",
    {HFR_CLI_GROUP(report_options)},
    1,
};

typedef struct ReportArgs {
    const char *dir, *out;
    int quiet, help;
} ReportArgs;

static HfrStatus report_option(void *user, int id, const char *v, HfrError *err)
{
    ReportArgs *a = user;
    if (id == OPT_OUTPUT)
        a->out = v;
    else if (id == OPT_QUIET)
        a->quiet = 1;
    else if (a->dir)
        return hfr_error_set(err, HFR_ERR_INPUT, "report: one RESULTS_DIR only (got %s and %s)", a->dir, v);
    else
        a->dir = v;
    return HFR_OK;
}

static HfrStatus parse(int argc, char **argv, ReportArgs *a, HfrError *err)
{
    memset(a, 0, sizeof *a);
    if (hfr_cli_parse(&hfr_cli_report, argc, argv, report_option, a, &a->help, err) != HFR_OK)
        return err->status;
    if (!a->dir && !a->help)
        return hfr_error_set(err, HFR_ERR_INPUT, "report: RESULTS_DIR is required (see hfr report --help)");
    return HFR_OK;
}

/* The folder and its results.csv must exist, and the output's folder be writable, before any work. */
static HfrStatus check_paths(const ReportArgs *a, char *csv, size_t csv_size, char *out, size_t out_size,
                             HfrError *err)
{
    if (!hfr_file_is_dir(a->dir))
        return hfr_error_set(err, HFR_ERR_IO, "%s: results folder does not exist", a->dir);
    int n = snprintf(csv, csv_size, "%s/results.csv", a->dir);
    int m = a->out ? snprintf(out, out_size, "%s", a->out) : snprintf(out, out_size, "%s/report.html", a->dir);
    if (n < 0 || (size_t)n >= csv_size || m < 0 || (size_t)m >= out_size)
        return hfr_error_set(err, HFR_ERR_IO, "%s: path too long", a->dir);
    if (!hfr_file_exists(csv))
        return hfr_error_set(err, HFR_ERR_IO, "%s: no results.csv (run hfr compare ... -o %s first)", csv, a->dir);
    if (hfr_file_is_dir(out))
        return hfr_error_set(err, HFR_ERR_IO, "%s: is a folder; -o names the HTML file to write", out);
    if (hfr_file_same(out, csv))
        return hfr_error_set(err, HFR_ERR_INPUT, "%s: the output is the results it reports (%s): an "
                             "output never replaces an input", out, csv);
    return hfr_file_check_output_dir(out, err);
}

static HfrStatus write_report(const ReportArgs *a, const char *csv, const char *out, HfrError *err)
{
    HfrReportResults results;
    HfrReportText page = {0};
    static HfrReportNotes notes;
    notes.count = 0;
    if (hfr_report_results_load(csv, &results, err) != HFR_OK)
        return err->status;
    if (results.row_count == 0)
        hfr_error_set(err, HFR_ERR_INPUT, "%s: no result rows (did hfr compare finish a configuration?)", csv);
    else if (hfr_report_html_build(a->dir, &results, &page, &notes, err) == HFR_OK &&
             hfr_file_make_output_dir(out, err) == HFR_OK && hfr_file_write_atomic(out, page.data, page.len, err) == HFR_OK) {
        if (results.torn_dropped && !a->quiet)
            fprintf(stderr, "hfr report: note: ignored the torn last line of %s\n", csv);
        for (int i = 0; i < notes.count && !a->quiet; i++)
            fprintf(stderr, "hfr report: note: %s\n", notes.lines[i]);
        hfr_path_print(stdout, out);
    }
    hfr_report_text_free(&page);
    hfr_report_results_free(&results);
    return err->status;
}

HfrStatus hfr_cmd_report(int argc, char **argv, HfrError *err)
{
    ReportArgs a;
    char csv[4096], out[4096];
    if (parse(argc, argv, &a, err) != HFR_OK)
        return err->status;
    if (a.help) {
        hfr_cli_print_help(&hfr_cli_report, stdout);
        return HFR_OK;
    }
    if (check_paths(&a, csv, sizeof csv, out, sizeof out, err) != HFR_OK)
        return err->status;
    return write_report(&a, csv, out, err);
}
