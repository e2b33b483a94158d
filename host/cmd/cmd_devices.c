#include <stdio.h>
#include <stdlib.h>

#include "base/cli_options.h"
#include "cl/cl_runtime.h"
#include "cmd/commands.h"

/* No options but --help: the table still gives the command its help and its messages. */
const HfrCliCommand hfr_cli_devices = {
    "devices", "",
    "Lists the OpenCL platforms and devices; * marks the one a command uses by default\n"
    "($HFR_DEVICE, else the first CPU device). --device takes a type (cpu, gpu, accelerator),\n"
    "an index or part of a name; host is the native C renderer (render only).",
    {{NULL, 0}},
    0,
};

static HfrStatus no_operands(void *user, int id, const char *value, HfrError *err)
{
    (void)user, (void)id;
    return hfr_error_set(err, HFR_ERR_INPUT, "devices: takes no arguments (got %s)", value);
}

HfrStatus hfr_cmd_devices(int argc, char **argv, HfrError *err)
{
    int help = 0;
    if (hfr_cli_parse(&hfr_cli_devices, argc, argv, no_operands, NULL, &help, err) != HFR_OK)
        return err->status;
    if (help) {
        hfr_cli_print_help(&hfr_cli_devices, stdout);
        return HFR_OK;
    }
    HfrClDevice *devices = NULL;
    int count = 0, chosen = 0;
    if (hfr_cl_runtime_list(&devices, &count, err) != HFR_OK)
        return err->status;
    HfrError ignored; /* a bad HFR_DEVICE must not stop the listing */
    hfr_error_clear(&ignored);
    if (hfr_cl_runtime_select(devices, count, NULL, &chosen, &ignored) != HFR_OK)
        chosen = -1;
    for (int i = 0; i < count; i++) {
        const HfrClDevice *d = &devices[i];
        printf("%c %d: %s | %s | %s | %s | driver %s | %u compute units | %.0f MiB (max alloc %.0f MiB)\n",
               i == chosen ? '*' : ' ', d->index, d->platform_name, d->name,
               hfr_cl_runtime_type_name(d->type), d->version, d->driver_version, d->compute_units,
               (double)d->global_mem / 1048576.0, (double)d->max_alloc / 1048576.0);
    }
    free(devices);
    return HFR_OK;
}
