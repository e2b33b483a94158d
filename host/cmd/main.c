/* hfr: dispatches commands; the only place that prints errors and chooses the exit status. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd/cli_args.h"
#include "cmd/commands.h"
#include "base/file_util.h"
#include "cl/cl_runtime.h"
#include "io/image_io.h"
#include "version.h"

/* OpenImageIO 2.4 leaks a libpng read error's message (31 bytes a truncated PNG: docs/hardening.md,
 * "What was found"), now in hfr's own process. Read only by sanitizer builds. LeakSanitizer's
 * fast unwinder stops in libstdc++ (no frame pointers), so the suppression also names the frame
 * it sees there, as tests/fuzz/fuzz_texture.c does; the slow unwinder would see OIIO's frames
 * but slows every allocation of PoCL's LLVM. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:PngReadCallback\nleak:basic_string*_M_assign\n";
}
/* The suppression is expected: do not list it after every leak check. */
const char *__lsan_default_options(void);
const char *__lsan_default_options(void) { return "print_suppressions=0"; }

static const char *usage =
    "usage: hfr COMMAND [options]\n"
    "commands:\n"
    "  render SCENE   render a scene to PNG and EXR (hfr render --help)\n"
    "  grid SCENE     every technique side by side, labelled (hfr grid --help)\n"
    "  compare SCENE  measure techniques against the exact reference (hfr compare --help)\n"
    "  gen PATTERN    generate procedural height, albedo and normal maps (hfr gen --list)\n"
    "  report DIR     the results of hfr compare as one offline HTML page (hfr report --help)\n"
    "  bench          time every technique, scaling fits and speed targets (hfr bench --help)\n"
    "  devices        list OpenCL platforms and devices (hfr devices --help)\n"
    "  help COMMAND   the command's options, what they do and their defaults\n"
    "  --version      print the version, the OpenCL platforms and the image libraries\n";

/* An interrupted run removes its temp file, so no partial output survives. */
static void on_signal(int sig)
{
    hfr_file_remove_tracked_temps();
    signal(sig, SIG_DFL);
    raise(sig);
}

/* stdout carries the paths written: a full or closed stdout is a failed run, not a silent one. */
static void check_stdout(HfrError *err)
{
    if ((fflush(stdout) != 0 || ferror(stdout)) && err->status == HFR_OK)
        hfr_error_set(err, HFR_ERR_IO, "standard output: could not be written (%s)", strerror(errno));
}

/* `hfr help CMD` is `hfr CMD --help`. */
static void help_command(int argc, char **argv, HfrError *err)
{
    const HfrCliCommand *c = argc == 1 ? hfr_cli_find_command(argv[0]) : NULL;
    if (argc == 0)
        fputs(usage, stdout);
    else if (c)
        hfr_cli_print_help(c, stdout);
    else
        hfr_error_set(err, HFR_ERR_INPUT, "help: %s: no such command (see hfr --help)",
                      argc > 1 ? "one COMMAND only" : argv[0]);
}

/* The version, and what it runs on: each OpenCL platform (none loading is said, not an
 * error) and the image libraries loaded. */
static void print_version(void)
{
    char oiio[32], exr[64];
    hfr_image_io_oiio_version(oiio, sizeof oiio);
    hfr_image_io_exr_version(exr, sizeof exr);
    printf("hfr %s\n", HFR_VERSION);
    HfrClDevice *devices = NULL;
    int count = 0;
    HfrError ignored;
    hfr_error_clear(&ignored);
    if (hfr_cl_runtime_list(&devices, &count, &ignored) != HFR_OK || count == 0)
        printf("OpenCL: no platform loaded (%s)\n", ignored.status ? ignored.message : "no devices");
    for (int i = 0; i < count; i++)
        if (i == 0 || strcmp(devices[i].platform_name, devices[i - 1].platform_name) != 0)
            printf("OpenCL: %s, driver %s (%s)\n", devices[i].platform_name,
                   devices[i].driver_version, devices[i].version);
    free(devices);
    printf("OpenImageIO %s\nOpenEXR %s\n", oiio, exr);
}

int main(int argc, char **argv)
{
    /* a hang-up or a reader gone (SIGPIPE) ends the run as an interrupt does, temps removed;
     * past a file-size limit (ulimit -f) a write fails with EFBIG and says so, instead of the
     * process dying with no message */
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    signal(SIGHUP, on_signal);
    signal(SIGPIPE, on_signal);
    signal(SIGXFSZ, SIG_IGN);
    if (argc < 2) {
        fputs(usage, stderr);
        return HFR_ERR_INPUT;
    }
    HfrError err;
    hfr_error_clear(&err);
    const char *cmd = argv[1];
    char *command_line = hfr_cli_args_join(argc, argv);
    if (strcmp(cmd, "render") == 0)
        hfr_cmd_render(argc - 2, argv + 2, command_line ? command_line : "", &err);
    else if (strcmp(cmd, "grid") == 0)
        hfr_cmd_grid(argc - 2, argv + 2, &err);
    else if (strcmp(cmd, "compare") == 0)
        hfr_cmd_compare(argc - 2, argv + 2, &err);
    else if (strcmp(cmd, "gen") == 0)
        hfr_cmd_gen(argc - 2, argv + 2, &err);
    else if (strcmp(cmd, "report") == 0)
        hfr_cmd_report(argc - 2, argv + 2, &err);
    else if (strcmp(cmd, "bench") == 0)
        hfr_cmd_bench(argc - 2, argv + 2, &err);
    else if (strcmp(cmd, "devices") == 0)
        hfr_cmd_devices(argc - 2, argv + 2, &err);
    else if (strcmp(cmd, "help") == 0)
        help_command(argc - 2, argv + 2, &err);
    else if (strcmp(cmd, "--version") == 0)
        print_version();
    else if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0)
        fputs(usage, stdout);
    else
        hfr_error_set(&err, HFR_ERR_INPUT, "unknown command %s (see hfr --help)", cmd);
    free(command_line);
    check_stdout(&err);
    if (err.status != HFR_OK)
        fprintf(stderr, "hfr: %s\n", err.message);
    return (int)err.status;
}
