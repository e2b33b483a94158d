#include "render/cpu_strips.h"

#include <stdlib.h>

static int round_down(int rows, int block)
{
    int r = rows / block * block;
    return r < block ? block : r;
}

void hfr_cpu_strips_init(HfrCpuStrips *s, int height, int block, double target, int fixed_rows)
{
    s->height = height > 0 ? height : 1;
    s->block = block > 0 ? block : 1;
    s->target = target;
    s->fixed_rows = target > 0 ? 0 : fixed_rows > 0 ? fixed_rows : s->height;
    s->launches = 0;
    int first = (s->height + HFR_CPU_STRIP_FIRST_FRACTION - 1) / HFR_CPU_STRIP_FIRST_FRACTION;
    s->next = s->fixed_rows ? s->fixed_rows : (first + s->block - 1) / s->block * s->block;
}

int hfr_cpu_strips_rows(const HfrCpuStrips *s, int row)
{
    int left = s->height - row;
    int rows = s->next;
    /* a last launch of less than a quarter of this one: folded into it */
    if (!s->fixed_rows && left - rows < rows / 4)
        rows = left;
    return rows < left ? rows : left;
}

void hfr_cpu_strips_done(HfrCpuStrips *s, int row, int rows, double seconds)
{
    s->launches++;
    if (s->fixed_rows || rows <= 0)
        return;
    int left = s->height - row - rows;
    double pace = seconds > 1e-6 ? rows / seconds : 1e9; /* rows a second */
    if (s->launches == 1 && left / pace < HFR_CPU_STRIP_SHORT_FRAME) {
        s->next = left > 0 ? left : s->block; /* over before a bar shows: one more launch */
        return;
    }
    double want = pace * s->target;
    double most = (double)rows * HFR_CPU_STRIP_GROWTH;
    s->next = round_down(want < most ? (int)want : (int)most, s->block);
}

HfrStatus hfr_cpu_strips_target(double *seconds, HfrError *err)
{
    const char *env = getenv("HFR_CPU_STRIP_SECONDS");
    *seconds = HFR_CPU_STRIP_SECONDS;
    if (!env || !*env)
        return HFR_OK;
    char *end;
    double v = strtod(env, &end);
    if (*end != '\0' || !(v >= 0 && v <= 60))
        return hfr_error_set(err, HFR_ERR_INPUT, "HFR_CPU_STRIP_SECONDS=%s: expected seconds in "
                             "[0, 60] (0: fixed strips)", env);
    *seconds = v;
    return HFR_OK;
}
