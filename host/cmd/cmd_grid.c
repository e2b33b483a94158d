/* hfr grid: the same scene rendered with several techniques, side by side and labelled. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/progress.h"
#include "cl/cl_runtime.h"
#include "cmd/cli_args.h"
#include "cmd/commands.h"
#include "base/path_print.h"
#include "base/file_util.h"
#include "io/image_io.h"
#include "render/render.h"
#include "render/tone_map.h"
#include "scene/scene.h"

#define MAX_CELLS 16

enum { OPT_TECHNIQUES = HFR_OPT_RENDER_END, OPT_COLUMNS };

static const HfrCliOption grid_options[] = {
    {"output", 'o', "FILE", "the grid image: .png, .jpg or .tif; missing folders are made "
     "(required)", NULL, HFR_OPT_OUTPUT},
    {"techniques", 0, "A,B,...", "the cells' techniques, in order",
     "every technique", OPT_TECHNIQUES},
    {"columns", 0, "N", "cells a row, in [1, 16]", "4", OPT_COLUMNS},
    {"progress", 0, NULL, "show the progress bar even when stderr is not a terminal", NULL,
     HFR_OPT_PROGRESS},
};

const HfrCliCommand hfr_cli_grid = {
    "grid", "SCENE",
    "Renders SCENE once a technique and writes the frames side by side, each labelled with its\n"
    "technique and what sets its cost; --width and --height are one cell's size.",
    {HFR_CLI_GROUP(grid_options), {hfr_cli_scene_options, HFR_CLI_SCENE_OPTIONS}},
    2,
};

typedef struct GridArgs {
    HfrRenderArgs render;
    char techniques[512];
    char *names[MAX_CELLS];
    int count, columns;
} GridArgs;

/* Every technique of the table, as the help says (tessellation too: its adaptive default
 * dices to the cell's pixels, so it costs what the cell's size does). */
static void default_techniques(char *out, size_t size)
{
    size_t n = 0;
    out[0] = '\0';
    for (int id = 0; id < HFR_TECHNIQUE_COUNT && n < size; id++)
        n += (size_t)snprintf(out + n, size - n, "%s%s", n ? "," : "", hfr_scene_technique_name(id));
}

static HfrStatus grid_option(void *user, int id, const char *v, HfrError *err)
{
    GridArgs *g = user;
    if (id == HFR_CLI_OPERAND && g->render.scene)
        return hfr_error_set(err, HFR_ERR_INPUT, "grid: unexpected argument %s", v);
    if (id == OPT_TECHNIQUES)
        snprintf(g->techniques, sizeof g->techniques, "%s", v);
    else if (id == OPT_COLUMNS && ((g->columns = atoi(v)) < 1 || g->columns > MAX_CELLS))
        return hfr_error_set(err, HFR_ERR_INPUT, "grid: --columns %s: must be in [1, %d]", v, MAX_CELLS);
    else if (id != OPT_COLUMNS)
        return hfr_cli_args_render_option(&g->render, id, v, err);
    return HFR_OK;
}

static HfrStatus parse(int argc, char **argv, GridArgs *g, HfrError *err)
{
    memset(&g->render, 0, sizeof g->render);
    default_techniques(g->techniques, sizeof g->techniques);
    g->columns = 4;
    if (hfr_cli_parse(&hfr_cli_grid, argc, argv, grid_option, g, &g->render.help, err) != HFR_OK ||
        g->render.help)
        return err->status;
    if (!g->render.scene)
        return hfr_error_set(err, HFR_ERR_INPUT, "grid: no scene file given (usage: hfr grid SCENE -o grid.png)");
    g->count = 0;
    for (char *tok = strtok(g->techniques, ","); tok; tok = strtok(NULL, ","))
        if (g->count < MAX_CELLS)
            g->names[g->count++] = tok;
        else
            return hfr_error_set(err, HFR_ERR_INPUT, "grid: at most %d techniques", MAX_CELLS);
    return HFR_OK;
}

/* Loads the scene with the user's overrides plus the cell's technique. */
static HfrStatus load_cell_scene(const GridArgs *g, const char *technique, HfrScene *scene, HfrError *err)
{
    const char *sets[HFR_SCENE_MAX_SETS + HFR_CLI_SHORTHANDS + 1];
    char name_set[96];
    int n = g->render.set_count;
    memcpy(sets, g->render.sets, (size_t)n * sizeof sets[0]);
    snprintf(name_set, sizeof name_set, "technique.name=\"%.64s\"", technique);
    sets[n++] = name_set;
    return hfr_scene_load(g->render.scene, sets, n, scene, err);
}

/* "pom 8:32 secant:1": the name and what sets its cost. */
static void cell_label(const HfrSceneTechnique *t, char *out, size_t size)
{
    static const char *const refine[] = {"", " secant:", " binary:"};
    int rasterized = hfr_technique_has(t->id, HFR_TRAIT_RASTERIZED);
    if (rasterized && t->tess_pixels > 0.0f)
        snprintf(out, size, "%s %g px", t->name, (double)t->tess_pixels);
    else if (rasterized)
        snprintf(out, size, "%s %dx%d", t->name, t->tess_level, t->tess_level);
    else if (!hfr_technique_has(t->id, HFR_TRAIT_SEARCHES))
        snprintf(out, size, "%s", t->name);
    else if (t->refine_kind == HFR_REFINE_NONE)
        snprintf(out, size, "%s %d:%d", t->name, t->min_steps, t->max_steps);
    else
        snprintf(out, size, "%s %d:%d%s%d", t->name, t->min_steps, t->max_steps,
                 refine[t->refine_kind], t->refine_steps);
}

/* The cell's colour goes in as its preview's: through the cell's exposure and tone curve,
 * row by row, so the grid's writer only encodes it. */
static void blit(HfrImage *grid, const HfrFrame *f, const HfrSceneOutput *output, int x0, int y0)
{
    HfrToneMap tone = hfr_tone_map_of(output);
    for (int y = 0; y < f->height; y++)
        hfr_tone_map_rgb(&tone, f->rgba + 4 * (size_t)y * (size_t)f->width, 4, (size_t)f->width,
                         grid->pixels + 3 * ((size_t)(y0 + y) * (size_t)grid->width + (size_t)x0));
}

/* The grid's image: cells of the first cell's size, `columns` a row. */
static void grid_extent(const GridArgs *g, int w, int h, int *width, int *height)
{
    int rows = (g->count + g->columns - 1) / g->columns;
    int cols = g->count < g->columns ? g->count : g->columns;
    *width = w * cols;
    *height = h * rows;
}

/* Made once the first cell has rendered: that cell's budget check counted it already. */
static HfrStatus make_grid(int width, int height, HfrImage *grid, HfrError *err)
{
    *grid = (HfrImage){width, height, 3, calloc((size_t)width * (size_t)height * 3, sizeof(float))};
    if (!grid->pixels)
        return hfr_error_set(err, HFR_ERR_INPUT, "grid: out of host memory for the %dx%d grid image "
                             "(%.1f MiB)", width, height, (double)width * height * 3 * sizeof(float) / 1048576.0);
    return HFR_OK;
}

static HfrStatus render_cell(HfrClContext *ctx, const GridArgs *g, int index, HfrImage *grid,
                             HfrError *err)
{
    static HfrScene scene;
    if (load_cell_scene(g, g->names[index], &scene, err) != HFR_OK)
        return err->status;
    int w = scene.camera.width, h = scene.camera.height, gw, gh;
    grid_extent(g, w, h, &gw, &gh);
    /* the grid's image is held beside every cell's frame: the frame's budget counts it */
    char what[96];
    snprintf(what, sizeof what, "the %dx%d grid of %d cells", gw, gh, g->count);
    HfrRenderOptions opt = {.no_cache = g->render.no_cache, .quiet = 1,
                            .memory_cap = g->render.memory_cap,
                            .held_bytes = (unsigned long long)gw * (unsigned long long)gh * 3u * sizeof(float),
                            .held_what = what, .fuse_shading = 1};
    HfrFrame frame;
    if (hfr_render_frame(ctx, &scene, &opt, &frame, err) != HFR_OK)
        return err->status;
    if (!grid->pixels && make_grid(gw, gh, grid, err) != HFR_OK) {
        hfr_render_frame_free(&frame);
        return err->status;
    }
    int x0 = (index % g->columns) * w, y0 = (index / g->columns) * h;
    blit(grid, &frame, &scene.output, x0, y0);
    hfr_render_frame_free(&frame);
    const float white[3] = {1.0f, 1.0f, 1.0f};
    int size = h / 14 < 12 ? 12 : h / 14;
    char label[96];
    cell_label(&scene.technique, label, sizeof label);
    return hfr_image_draw_text(grid, x0 + size / 2, y0 + size / 3, size, label, white, err);
}

/* The cells in order, the bar counting images (the cells' own frames are quiet). */
static HfrStatus render_cells(HfrClContext *ctx, const GridArgs *g, HfrImage *grid, HfrError *err)
{
    HfrProgress bar;
    hfr_progress_begin(&bar, "grid", "images", g->count, g->render.quiet, g->render.progress);
    for (int i = 0; i < g->count && err->status == HFR_OK; i++)
        if (render_cell(ctx, g, i, grid, err) == HFR_OK)
            hfr_progress_update(&bar, i + 1);
    hfr_progress_end(&bar);
    return err->status;
}

HfrStatus hfr_cmd_grid(int argc, char **argv, HfrError *err)
{
    static GridArgs g;
    if (parse(argc, argv, &g, err) == HFR_OK && g.render.help)
        hfr_cli_print_help(&hfr_cli_grid, stdout);
    else if (err->status == HFR_OK && !g.render.png)
        hfr_error_set(err, HFR_ERR_INPUT, "grid: -o grid.png is required");
    else if (err->status == HFR_OK && !hfr_image_writes_format(g.render.png))
        hfr_error_set(err, HFR_ERR_INPUT, "%s: the grid must end in .png, .jpg or .tif", g.render.png);
    else if (err->status == HFR_OK && hfr_file_check_output_dir(g.render.png, err) == HFR_OK) {
        HfrClContext ctx;
        HfrImage grid = {0, 0, 0, NULL};
        if (hfr_cl_runtime_open(g.render.device, &ctx, err) == HFR_OK) {
            render_cells(&ctx, &g, &grid, err);
            hfr_cl_runtime_close(&ctx);
        }
        if (err->status == HFR_OK && hfr_progress_wanted(g.render.quiet, g.render.progress))
            fprintf(stderr, "grid: writing %s (%dx%d)\n", g.render.png, grid.width, grid.height);
        if (err->status == HFR_OK && hfr_file_make_output_dir(g.render.png, err) == HFR_OK &&
            hfr_image_write_png(g.render.png, &grid, 8, 1, err) == HFR_OK)
            hfr_path_print(stdout, g.render.png);
        hfr_image_free(&grid);
    }
    return err->status;
}
