/* hfr compare's results files: rows appended to both files, a reopen that resumes, a torn
 * last line dropped, and a JSONL brought back in step with the CSV after a kill. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "study/compare_results.h"
#include "base/file_util.h"
#include "test_util.h"

static char dir[4096], csv[4200], jsonl[4200];

static HfrCompareRecord record(const char *key, double rms)
{
    HfrCompareRecord r;
    memset(&r, 0, sizeof r);
    r.key = key;
    r.scene = "scenes/a, \"quoted\".json"; /* needs CSV quoting */
    r.map = "sine";
    r.technique = "pom";
    r.steps = "8:32";
    r.refine = "secant:1";
    r.device = "cpu";
    r.angle_deg = 30;
    r.width = 64, r.height = 48, r.texels_u = 512, r.texels_v = 256;
    r.stats.ref_pixels = 100;
    r.stats.rms_uv = rms;
    r.stats.max_uv = NAN; /* written empty / null */
    r.kernel_ms = 1.5;
    return r;
}

static char *slurp(const char *path)
{
    char *data = NULL;
    HfrError err;
    hfr_error_clear(&err);
    if (hfr_file_read_all(path, &data, NULL, &err) != HFR_OK)
        return NULL;
    return data;
}

static int count_lines(const char *s)
{
    int n = 0;
    for (; s && *s; s++)
        n += *s == '\n';
    return n;
}

static void append_raw(const char *path, const char *text)
{
    FILE *f = fopen(path, "a");
    fputs(text, f);
    fclose(f);
}

static HfrStatus open_append(const char *const *keys, int n, HfrCompareResults *r)
{
    HfrError err;
    hfr_error_clear(&err);
    if (hfr_compare_results_open(dir, r, &err) != HFR_OK) {
        fprintf(stderr, "open: %s\n", err.message);
        return err.status;
    }
    for (int i = 0; i < n && err.status == HFR_OK; i++) {
        HfrCompareRecord rec = record(keys[i], 0.25 * i);
        hfr_compare_results_append(r, &rec, &err);
    }
    return err.status;
}

static void test_formats(void)
{
    HfrError err;
    hfr_error_clear(&err);
    HfrCompareRecord rec = record("k|1", 0.125);
    char *c = NULL, *j = NULL, *j2 = NULL;
    CHECK(hfr_compare_results_csv_line(&rec, &c, &err) == HFR_OK);
    CHECK(hfr_compare_results_json_line(&rec, &j, &err) == HFR_OK);
    CHECK_STR_CONTAINS(c, "k|1,\"scenes/a, \"\"quoted\"\".json\",sine,30,pom,8:32,secant:1,64,48,512,256,100,0.125,,");
    CHECK_STR_CONTAINS(j, "{\"config\":\"k|1\",\"scene\":\"scenes/a, \\\"quoted\\\".json\"");
    CHECK_STR_CONTAINS(j, "\"max_uv_texels\":null");
    CHECK_STR_CONTAINS(j, "\"steps\":\"8:32\"");
    c[strlen(c) - 1] = '\0';
    CHECK(hfr_compare_results_csv_to_json(c, &j2, &err) == HFR_OK);
    CHECK(j2 && strcmp(j, j2) == 0); /* a repaired JSONL line is the line the run would write */
    free(c), free(j), free(j2);
    CHECK(hfr_compare_results_csv_to_json("a,b,c", &j2, &err) == HFR_ERR_INPUT);
    free(j2);
}

static void test_resume(void)
{
    HfrCompareResults r;
    const char *keys[3] = {"a", "b", "c"};
    CHECK(open_append(keys, 2, &r) == HFR_OK);
    hfr_compare_results_close(&r);
    char *first = slurp(csv);
    CHECK(count_lines(first) == 3);
    CHECK(strncmp(first, hfr_compare_results_header(), strlen(hfr_compare_results_header())) == 0);

    /* a kill mid-row: a torn CSV line and a torn JSONL line; the rows before stay */
    append_raw(csv, "c,scenes/a.json,si");
    append_raw(jsonl, "{\"config\":\"c\",\"sce");
    CHECK(open_append(NULL, 0, &r) == HFR_OK);
    CHECK(r.key_count == 2 && hfr_compare_results_has(&r, "a") && hfr_compare_results_has(&r, "b") &&
          !hfr_compare_results_has(&r, "c"));
    hfr_compare_results_close(&r);
    char *cut = slurp(csv), *js = slurp(jsonl);
    CHECK(cut && strcmp(cut, first) == 0);
    CHECK(count_lines(js) == 2 && js[strlen(js) - 1] == '\n');
    free(cut), free(js);

    /* killed between the CSV row and its JSONL row: the JSONL gets the missing row */
    CHECK(open_append(keys + 2, 1, &r) == HFR_OK);
    hfr_compare_results_close(&r);
    char *full_js = slurp(jsonl);
    js = slurp(jsonl);
    char *last = strrchr(js, '{'); /* drop the last JSONL row */
    *last = '\0';
    FILE *f = fopen(jsonl, "w");
    fputs(js, f);
    fclose(f);
    CHECK(open_append(NULL, 0, &r) == HFR_OK);
    CHECK(r.key_count == 3);
    hfr_compare_results_close(&r);
    free(js);
    js = slurp(jsonl);
    CHECK(js && strcmp(js, full_js) == 0);
    free(js);

    /* a JSONL row the CSV does not have (or the JSONL lost entirely) follows the CSV */
    append_raw(jsonl, "{\"config\":\"zzz\"}\n");
    CHECK(open_append(NULL, 0, &r) == HFR_OK);
    hfr_compare_results_close(&r);
    js = slurp(jsonl);
    CHECK(js && strcmp(js, full_js) == 0);
    free(js);
    remove(jsonl);
    CHECK(open_append(NULL, 0, &r) == HFR_OK);
    hfr_compare_results_close(&r);
    js = slurp(jsonl);
    CHECK(js && strcmp(js, full_js) == 0);
    free(js), free(full_js), free(first);
}

static void test_bad_header(void)
{
    HfrError err;
    hfr_error_clear(&err);
    FILE *f = fopen(csv, "w");
    fputs("config,other\nx,y\n", f);
    fclose(f);
    CHECK(hfr_compare_results_check(dir, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "columns differ");
    char *after = slurp(csv);
    CHECK(after && strcmp(after, "config,other\nx,y\n") == 0); /* untouched */
    free(after);
}

int main(void)
{
    const char *tmp = getenv("HFR_TEST_TMP");
    snprintf(dir, sizeof dir, "%s/compare_results", tmp ? tmp : "/tmp");
    mkdir(tmp ? tmp : "/tmp", 0777);
    mkdir(dir, 0777);
    snprintf(csv, sizeof csv, "%s/results.csv", dir);
    snprintf(jsonl, sizeof jsonl, "%s/results.jsonl", dir);
    remove(csv);
    remove(jsonl);
    test_formats();
    test_resume();
    test_bad_header();
    return test_report("test_compare_results");
}
