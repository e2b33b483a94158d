#include <stdio.h>
#include <stdlib.h>

#include "cl/cl_runtime.h"
#include "cmd/commands.h"

HfrStatus hfr_cmd_devices(int argc, char **argv, HfrError *err)
{
    (void)argv;
    if (argc > 0)
        return hfr_error_set(err, HFR_ERR_INPUT, "devices: takes no arguments");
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
