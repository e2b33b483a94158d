/* The hfr commands; each returns a status and fills err, only main.c prints errors. */
#ifndef HFR_COMMANDS_H
#define HFR_COMMANDS_H

#include "base/cli_options.h"
#include "base/error.h"

/* argv[0] is the first argument after the command name. */
HfrStatus hfr_cmd_render(int argc, char **argv, const char *command_line, HfrError *err);
HfrStatus hfr_cmd_devices(int argc, char **argv, HfrError *err);
HfrStatus hfr_cmd_gen(int argc, char **argv, HfrError *err);
HfrStatus hfr_cmd_grid(int argc, char **argv, HfrError *err);
HfrStatus hfr_cmd_compare(int argc, char **argv, HfrError *err);
HfrStatus hfr_cmd_report(int argc, char **argv, HfrError *err);
HfrStatus hfr_cmd_bench(int argc, char **argv, HfrError *err);

/* Each command's option table (its parser and its --help), and all of them, NULL-terminated,
 * for `hfr help CMD` and the tests. */
extern const HfrCliCommand hfr_cli_grid, hfr_cli_report, hfr_cli_gen, hfr_cli_bench, hfr_cli_devices;
extern const HfrCliCommand *const hfr_cli_commands[];
const HfrCliCommand *hfr_cli_find_command(const char *name);

#endif
