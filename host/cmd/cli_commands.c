/* Every command's option table in one list: `hfr help CMD` prints from it, and the tests walk
 * it (tests/host/test_cli_options.c). */
#include <string.h>

#include "cmd/cli_args.h"
#include "cmd/commands.h"
#include "study/compare_args.h"

const HfrCliCommand *const hfr_cli_commands[] = {&hfr_cli_render, &hfr_cli_grid, &hfr_cli_compare,
                                                 &hfr_cli_report, &hfr_cli_gen, &hfr_cli_bench,
                                                 &hfr_cli_devices, NULL};

const HfrCliCommand *hfr_cli_find_command(const char *name)
{
    for (int i = 0; hfr_cli_commands[i]; i++)
        if (strcmp(hfr_cli_commands[i]->name, name) == 0)
            return hfr_cli_commands[i];
    return NULL;
}
