#include "commands.h"

HfrStatus hfr_cmd_gen(int argc, char **argv, HfrError *err)
{
    (void)argc;
    (void)argv;
    return hfr_error_set(err, HFR_ERR_INPUT, "gen: not built yet");
}
