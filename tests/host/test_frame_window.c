/* --crop's text and bounds (host/render/frame_window.c): four integers and nothing else, every
 * bound checked with a line naming --crop, and the window a frame and its camera get from it:
 * the image is the crop, the camera's frame stays the scene's. */
#include "render/frame_window.h"
#include "render/render_params.h"
#include "shared/hfr_primary.h"
#include "test_util.h"

static int parses(const char *text, HfrCrop *crop, HfrError *err)
{
    memset(err, 0, sizeof *err);
    return hfr_frame_window_parse(text, crop, err) == HFR_OK;
}

static void test_parse(void)
{
    HfrCrop c;
    HfrError err;
    CHECK(parses("3,5,37,29", &c, &err) && c.x0 == 3 && c.y0 == 5 && c.x1 == 37 && c.y1 == 29);
    const char *bad[] = {"", "3,5,37", "3,5,37,29,1", "3,5,37,", ",5,37,29", "a,5,37,29", "3.5,5,37,29",
                         " 3,5,37,29", "3, 5,37,29", "+3,5,37,29", "3,5,37,29 ", "3,5,37,99999999999",
                         "3,5,37,0x1d"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        CHECK(!parses(bad[i], &c, &err));
        CHECK(err.status == HFR_ERR_INPUT);
        CHECK_STR_CONTAINS(err.message, "--crop");
        CHECK_STR_CONTAINS(err.message, "expected x0,y0,x1,y1");
    }
    /* what needs no frame is refused at once; 0,0,0,0 is not "no crop" */
    CHECK(!parses("-1,5,37,29", &c, &err));
    CHECK_STR_CONTAINS(err.message, "x0 -1 is negative");
    CHECK(!parses("3,5,3,29", &c, &err));
    CHECK_STR_CONTAINS(err.message, "x1 3 must be greater than x0 3");
    CHECK(!parses("3,29,37,5", &c, &err));
    CHECK_STR_CONTAINS(err.message, "y1 5 must be greater than y0 29");
    CHECK(!parses("0,0,0,0", &c, &err));
}

static void test_bounds(void)
{
    HfrCrop none = {0, 0, 0, 0}, whole = {0, 0, 64, 48}, past_x = {0, 0, 65, 48}, past_y = {0, 1, 64, 49};
    HfrError err;
    memset(&err, 0, sizeof err);
    CHECK(hfr_frame_window_check(&none, "s.json", 64, 48, &err) == HFR_OK);
    CHECK(hfr_frame_window_check(&whole, "s.json", 64, 48, &err) == HFR_OK);
    CHECK(hfr_frame_window_check(&past_x, "s.json", 64, 48, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "s.json: --crop 0,0,65,48: x1 65 is past the frame's width 64");
    memset(&err, 0, sizeof err);
    CHECK(hfr_frame_window_check(&past_y, "s.json", 64, 48, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "y1 49 is past the frame's height 48");
}

static void test_window(void)
{
    HfrCrop crop = {3, 5, 37, 29}, none = {0, 0, 0, 0};
    HfrFrame f;
    hfr_frame_window_set(&f, 64, 48, &crop);
    CHECK(f.width == 34 && f.height == 24 && f.origin_x == 3 && f.origin_y == 5);
    CHECK(f.frame_width == 64 && f.frame_height == 48);
    hfr_frame_window_set(&f, 64, 48, &none);
    CHECK(f.width == 64 && f.height == 48 && f.origin_x == 0 && f.origin_y == 0);
    /* the camera of a crop: its image is the crop, its rays the frame's */
    HfrRenderParams p;
    memset(&p, 0, sizeof p);
    p.camera.width = p.camera.frame_width = 64;
    p.camera.height = p.camera.frame_height = 48;
    p.camera.forward = hfr_vec3(0, 0, -1);
    p.camera.right = hfr_vec3(1, 0, 0);
    p.camera.up = hfr_vec3(0, 1, 0);
    hfr_float4 full = hfr_primary_direction(&p.camera, 40, 30);
    hfr_render_params_window(&p, 3, 5, 34, 24);
    CHECK(p.camera.width == 34 && p.camera.height == 24 && p.camera.frame_width == 64);
    hfr_float4 cropped = hfr_primary_direction(&p.camera, 37, 25);
    CHECK(memcmp(&full, &cropped, sizeof full) == 0);
}

int main(void)
{
    test_parse();
    test_bounds();
    test_window();
    return test_report("test_frame_window");
}
