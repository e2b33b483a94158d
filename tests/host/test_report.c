/* hfr report's pieces without the command: the results.csv reader (RFC 4180 quoting, torn
 * last line, missing columns), the summary picks, image names, base64 and HTML escaping. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study/compare_images.h"
#include "study/report_embed.h"
#include "study/report_results.h"
#include "study/report_summary.h"
#include "study/report_text.h"
#include "test_util.h"

/* The required columns, in docs/compare.md's order, with two optional ones between. */
#define HEADER "config,scene,map,angle_deg,technique,steps,refine,width,height,texels_u,rms_uv_texels," \
               "max_uv_texels,layer_error_pct,fetches_mean,device\n"

static int parse(const char *text, HfrReportResults *r, HfrError *err)
{
    hfr_error_clear(err);
    return hfr_report_results_parse(text, strlen(text), "t.csv", r, err);
}

static void test_quoting(void)
{
    const char *csv = HEADER
        "\"a, \"\"b\"\"|m|30|pom|8|secant:1|64x48\",\"a, \"\"b\"\"\",m,30,pom,8,secant:1,64,48,256,0.25,1.5,2,9.5,dev\r\n"
        "k2,\"two\nlines\",m,60,steep,16,none,64,48,256,,3,4,10,\"dev, inc\"\n";
    HfrReportResults r;
    HfrError err;
    CHECK(parse(csv, &r, &err) == HFR_OK);
    CHECK(r.row_count == 2 && r.column_count == 15 && !r.torn_dropped);
    if (r.row_count == 2) {
        CHECK(strcmp(r.rows[0].config, "a, \"b\"|m|30|pom|8|secant:1|64x48") == 0);
        CHECK(strcmp(r.rows[0].scene, "a, \"b\"") == 0);
        CHECK_NEAR(r.rows[0].rms_uv, 0.25, 0);
        CHECK_NEAR(r.rows[0].fetches_mean, 9.5, 0);
        CHECK(strcmp(r.rows[0].device, "dev") == 0); /* CRLF is not part of the field */
        CHECK(strcmp(r.rows[0].size, "64x48") == 0);
        CHECK(strcmp(r.rows[1].scene, "two\nlines") == 0);
        CHECK(isnan(r.rows[1].rms_uv)); /* empty: not measured */
        CHECK(strcmp(r.rows[1].device, "dev, inc") == 0);
        CHECK(r.rows[0].line == 2 && r.rows[1].line == 3);
    }
    hfr_report_results_free(&r);
}

static void test_torn_last_line(void)
{
    const char *csv = HEADER "k,s,m,30,pom,8,secant:1,64,48,256,0.25,1.5,2,9.5,dev\n"
                             "k2,s,m,30,pom,16,secant:1,64,48,256,0.1";
    HfrReportResults r;
    HfrError err;
    CHECK(parse(csv, &r, &err) == HFR_OK);
    CHECK(r.row_count == 1 && r.torn_dropped);
    hfr_report_results_free(&r);
    /* torn inside a quoted field, and a complete last row with its newline */
    CHECK(parse(HEADER "k,s,m,30,pom,8,secant:1,64,48,256,0.25,1.5,2,9.5,\"de", &r, &err) == HFR_OK);
    CHECK(r.row_count == 0 && r.torn_dropped);
    hfr_report_results_free(&r);
    CHECK(parse(HEADER "k,s,m,30,pom,8,secant:1,64,48,256,0.25,1.5,2,9.5,dev\n\n", &r, &err) == HFR_OK);
    CHECK(r.row_count == 1 && !r.torn_dropped); /* a trailing blank line is not a row */
    hfr_report_results_free(&r);
}

static void test_errors(void)
{
    HfrReportResults r;
    HfrError err;
    CHECK(parse("config,scene,map,angle_deg,technique,steps,refine,width,height,rms_uv_texels,"
                "max_uv_texels,layer_error_pct,device\nk,s,m,30,pom,8,secant:1,64,48,1,2,3,dev\n",
                &r, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "missing column \"fetches_mean\"");
    CHECK(parse(HEADER "k,s,m,30,pom,8\n", &r, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "t.csv:2: 6 fields, the header has 15");
    CHECK(parse(HEADER "k,s,m,thirty,pom,8,secant:1,64,48,256,0.25,1.5,2,9.5,dev\n", &r, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "t.csv:2: column angle_deg: \"thirty\" is not a number");
    CHECK(parse(HEADER "\"k\"x,s,m,30,pom,8,secant:1,64,48,256,0.25,1.5,2,9.5,dev\n", &r, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "t.csv:2: text after a closing quote");
    CHECK(parse("config,scene", &r, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "no complete header line");
    CHECK(parse("", &r, &err) == HFR_ERR_INPUT);
    hfr_error_clear(&err);
    CHECK(hfr_report_results_load("/nonexistent/results.csv", &r, &err) == HFR_ERR_IO);
}

static void test_fixture(const char *data)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/results/results.csv", data);
    HfrReportResults r;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_report_results_load(path, &r, &err) == HFR_OK);
    CHECK(r.row_count == 49 && r.column_count == 26);
    if (r.row_count != 49) {
        hfr_report_results_free(&r);
        return;
    }
    CHECK(strcmp(r.rows[0].scene, "relief <demo>, \"v1\"") == 0);

    HfrReportValues v;
    CHECK(hfr_report_summary_distinct(&r, HFR_REPORT_STEPS, &v, &err) == HFR_OK);
    CHECK(v.count == 2 && strcmp(v.items[0], "8") == 0 && strcmp(v.items[1], "32") == 0);
    hfr_report_summary_values_free(&v);
    CHECK(hfr_report_summary_distinct(&r, HFR_REPORT_TECHNIQUE, &v, &err) == HFR_OK);
    CHECK(v.count == 6 && strcmp(v.items[0], "parallax") == 0 && strcmp(v.items[5], "exact") == 0);
    hfr_report_summary_values_free(&v);

    /* sine at 30 degrees: pom 8 secant:2 is the cheapest under 0.5 texel, relief 32 binary:6 the best */
    HfrReportView view = {NULL, "sine", "30", NULL};
    char label[256];
    int cheap = hfr_report_summary_cheapest(&r, &view, 0.5);
    CHECK(cheap >= 0);
    hfr_report_summary_label(&r.rows[cheap], label, sizeof label);
    CHECK(strcmp(label, "pom 8 secant:2") == 0);
    int best = hfr_report_summary_most_accurate(&r, &view);
    hfr_report_summary_label(&r.rows[best], label, sizeof label);
    CHECK(strcmp(label, "relief 32 binary:6") == 0); /* the exact reference is left out */
    view.technique = "steep";
    CHECK(hfr_report_summary_cheapest(&r, &view, 0.5) < 0);
    hfr_report_summary_label(&r.rows[hfr_report_summary_most_accurate(&r, &view)], label, sizeof label);
    CHECK(strcmp(label, "steep 32") == 0);

    int worst[6];
    CHECK(hfr_report_summary_worst(&r, worst, 6) == 6);
    for (int i = 1; i < 6; i++)
        CHECK(r.rows[worst[i - 1]].max_uv >= r.rows[worst[i]].max_uv);
    char slug[512];
    hfr_compare_images_slug(r.rows[worst[0]].config, slug, sizeof slug); /* its images' name */
    CHECK(strncmp(slug, "relief__demo____v1_-bricks-parallax-a30-64x48-", 46) == 0 && strlen(slug) == 58);
    hfr_report_results_free(&r);
}

static void test_text(void)
{
    static const char *const plain[] = {"", "f", "fo", "foo", "foob", "fooba", "foobar"};
    static const char *const coded[] = {"", "Zg==", "Zm8=", "Zm9v", "Zm9vYg==", "Zm9vYmE=", "Zm9vYmFy"};
    for (int i = 0; i < 7; i++) {
        HfrReportText t = {0};
        hfr_report_embed_base64(&t, (const unsigned char *)plain[i], strlen(plain[i]));
        CHECK(strcmp(t.data ? t.data : "", coded[i]) == 0); /* RFC 4648 section 10 */
        hfr_report_text_free(&t);
    }
    HfrReportText t = {0};
    hfr_report_text_escape(&t, "a<b>&\"c\"'d'");
    CHECK(strcmp(t.data, "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39;") == 0);
    hfr_report_text_free(&t);
}

static void test_listing(const char *data)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/results/images", data);
    HfrReportFiles files;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_report_embed_list(dir, &files, &err) == HFR_OK);
    CHECK(files.count == 6);
    for (int i = 1; i < files.count; i++)
        CHECK(strcmp(files.names[i - 1], files.names[i]) < 0);
    hfr_report_embed_list_free(&files);
    CHECK(hfr_report_embed_list("/nonexistent", &files, &err) == HFR_OK && files.count == 0);
    snprintf(dir, sizeof dir, "%s/results/results.csv", data);
    HfrReportText t = {0};
    int width = -1;
    CHECK(hfr_report_embed_png(&t, dir, &width, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "not a PNG file");
    snprintf(dir, sizeof dir, "%s/results/images/relief__demo____v1_-sine-parallax-a30-64x48-ab17fd533087_error.png", data);
    hfr_report_text_free(&t);
    CHECK(hfr_report_embed_png(&t, dir, &width, &err) == HFR_OK && width == 4); /* read from its IHDR */
    hfr_report_text_free(&t);
}

int main(void)
{
    const char *data = getenv("HFR_TEST_DATA");
    test_quoting();
    test_torn_last_line();
    test_errors();
    test_text();
    if (data) {
        test_fixture(data);
        test_listing(data);
    } else {
        fprintf(stderr, "test_report: HFR_TEST_DATA not set, fixture checks skipped\n");
    }
    return test_report("test_report");
}
