/* The hfr commands; each returns a status and fills err, only main.c prints errors. */
#ifndef HFR_COMMANDS_H
#define HFR_COMMANDS_H

#include "base/error.h"

/* argv[0] is the first argument after the command name. */
HfrStatus hfr_cmd_render(int argc, char **argv, const char *command_line, HfrError *err);
HfrStatus hfr_cmd_devices(int argc, char **argv, HfrError *err);
HfrStatus hfr_cmd_gen(int argc, char **argv, HfrError *err);
HfrStatus hfr_cmd_grid(int argc, char **argv, HfrError *err);
HfrStatus hfr_cmd_compare(int argc, char **argv, HfrError *err);
HfrStatus hfr_cmd_report(int argc, char **argv, HfrError *err);
HfrStatus hfr_cmd_bench(int argc, char **argv, HfrError *err);

#endif
