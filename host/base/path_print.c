/* See path_print.h. */
#include "base/path_print.h"

static int needs_quotes(const unsigned char *p)
{
    for (; *p; p++)
        if (*p < 0x20 || *p == 0x7f)
            return 1;
    return 0;
}

static void put_escaped(FILE *out, unsigned char c)
{
    switch (c) {
    case '\n': fputs("\\n", out); break;
    case '\t': fputs("\\t", out); break;
    case '\r': fputs("\\r", out); break;
    case '"': fputs("\\\"", out); break;
    case '\\': fputs("\\\\", out); break;
    default:
        if (c < 0x20 || c == 0x7f)
            fprintf(out, "\\x%02x", c);
        else
            fputc(c, out);
    }
}

void hfr_path_print(FILE *out, const char *path)
{
    const unsigned char *p = (const unsigned char *)path;
    if (!needs_quotes(p)) {
        fprintf(out, "%s\n", path);
        return;
    }
    fputc('"', out);
    for (; *p; p++)
        put_escaped(out, *p);
    fputs("\"\n", out);
}
