/* The option parser every command shares, over getopt_long (glibc): the command's table is
 * turned into getopt_long's arguments here, and into its --help by hfr_cli_print_help. */
#define _GNU_SOURCE
#include "base/cli_options.h"

#include <getopt.h>
#include <string.h>

#define MAX_OPTIONS 64
#define LONG_BASE 256 /* getopt_long's val for table entry k is LONG_BASE + k */

static const HfrCliOption help_option = {"help", 'h', NULL, "print this help and exit", NULL,
                                         HFR_CLI_HELP};

/* The command's options in one list, --help last. */
typedef struct Flat {
    const HfrCliOption *opt[MAX_OPTIONS];
    int count;
    struct option longs[MAX_OPTIONS + 1];
    char shorts[2 * MAX_OPTIONS + 2];
} Flat;

static void flatten(const HfrCliCommand *cmd, Flat *f)
{
    f->count = 0;
    for (int g = 0; g < cmd->group_count; g++)
        for (int i = 0; i < cmd->groups[g].count && f->count < MAX_OPTIONS - 1; i++)
            f->opt[f->count++] = &cmd->groups[g].options[i];
    f->opt[f->count++] = &help_option;
    int n = 0, s = 0;
    f->shorts[s++] = ':'; /* a missing value is ':', told apart from an unknown option */
    for (int k = 0; k < f->count; k++) {
        const HfrCliOption *o = f->opt[k];
        if (o->name)
            f->longs[n++] = (struct option){o->name, o->value ? required_argument : no_argument,
                                            NULL, LONG_BASE + k};
        if (o->short_name) {
            f->shorts[s++] = o->short_name;
            if (o->value)
                f->shorts[s++] = ':';
        }
    }
    f->longs[n] = (struct option){NULL, 0, NULL, 0};
    f->shorts[s] = '\0';
}

const char *hfr_cli_option_name(const HfrCliOption *o, char *buf, size_t size)
{
    if (o->name)
        snprintf(buf, size, "--%s", o->name);
    else
        snprintf(buf, size, "-%c", o->short_name);
    return buf;
}

static int find_short(const Flat *f, int c)
{
    for (int k = 0; k < f->count; k++)
        if (f->opt[k]->short_name == c)
            return k;
    return -1;
}

/* The table entry getopt_long's answer c stands for; -1 for none. */
static int entry_of(const Flat *f, int c)
{
    if (c >= LONG_BASE && c < LONG_BASE + f->count)
        return c - LONG_BASE;
    return c > 0 && c < LONG_BASE ? find_short(f, c) : -1;
}

/* The word as typed up to any '=': "--wid=3" -> "--wid". */
static void word_name(const char *word, char *out, size_t size)
{
    size_t n = strcspn(word, "=");
    snprintf(out, size, "%.*s", (int)(n < size ? n : size - 1), word);
}

/* getopt_long takes any unambiguous prefix of a long name; hfr wants names in full, so that an
 * option added later never changes what an old command line means. */
static int spelt_in_full(const char *word, const HfrCliOption *o)
{
    size_t n = strlen(o->name);
    return strncmp(word, "--", 2) == 0 && strncmp(word + 2, o->name, n) == 0 &&
           (word[2 + n] == '\0' || word[2 + n] == '=');
}

static HfrStatus unknown(const HfrCliCommand *cmd, const char *word, HfrError *err)
{
    char name[128];
    word_name(word, name, sizeof name);
    return hfr_error_set(err, HFR_ERR_INPUT, "%s: unknown option %s (see hfr %s --help)", cmd->name,
                         name, cmd->name);
}

/* getopt_long's '?' and ':' answers as hfr's one-line messages. */
static HfrStatus refused(const HfrCliCommand *cmd, const Flat *f, int c, char **argv, HfrError *err)
{
    char name[128], shortword[3] = {'-', (char)optopt, '\0'};
    int k = entry_of(f, optopt);
    if (k >= 0)
        hfr_cli_option_name(f->opt[k], name, sizeof name);
    if (c == ':') /* named as typed: -o or --output */
        return hfr_error_set(err, HFR_ERR_INPUT, "%s: %s needs a value", cmd->name,
                             optopt < LONG_BASE ? shortword : name);
    if (k >= 0 && f->opt[k]->name && !f->opt[k]->value) /* --quiet=1 */
        return hfr_error_set(err, HFR_ERR_INPUT, "%s: %s takes no value", cmd->name, name);
    return unknown(cmd, optopt ? shortword : argv[optind - 1], err);
}

/* `--width -o x`: the next word is an option, not the value the option lacks (a negative
 * number, "-5", goes on to the field's own check). */
static int looks_like_option(const char *v)
{
    return v[0] == '-' && (v[1] == '-' || (v[1] >= 'a' && v[1] <= 'z') || (v[1] >= 'A' && v[1] <= 'Z'));
}

static HfrStatus take(const HfrCliCommand *cmd, const Flat *f, int k, int longindex, char **argv,
                      HfrCliHandler handler, void *user, int *help, HfrError *err)
{
    const HfrCliOption *o = f->opt[k];
    int separate = optarg && optarg == argv[optind - 1]; /* `--opt value`, not `--opt=value` */
    const char *word = argv[optind - 1 - separate];
    char name[128];
    if (longindex >= 0)
        hfr_cli_option_name(o, name, sizeof name);
    else
        snprintf(name, sizeof name, "-%c", o->short_name);
    if (longindex >= 0 && !spelt_in_full(word, o))
        return unknown(cmd, word, err);
    if (separate && looks_like_option(optarg))
        return hfr_error_set(err, HFR_ERR_INPUT, "%s: %s needs a value, got the option %s", cmd->name,
                             name, optarg);
    if (o->id == HFR_CLI_HELP) {
        *help = 1;
        return HFR_OK;
    }
    return handler(user, o->id, o->value ? optarg : NULL, err);
}

HfrStatus hfr_cli_parse(const HfrCliCommand *cmd, int argc, char **argv, HfrCliHandler handler,
                        void *user, int *help, HfrError *err)
{
    static Flat f;
    flatten(cmd, &f);
    *help = 0;
    /* getopt_long reads argv[0] as the program's name: the command's name stands there */
    char *words[argc + 2];
    words[0] = (char *)cmd->name;
    memcpy(words + 1, argv, (size_t)argc * sizeof *argv);
    words[argc + 1] = NULL;
    int n = argc + 1;
    optind = 0; /* glibc: a full reset, for a second parse in one process */
    opterr = 0; /* its messages are not hfr's one line */
    for (;;) {
        int longindex = -1;
        int c = getopt_long(n, words, f.shorts, f.longs, &longindex);
        if (c == -1)
            break;
        int k = (c == '?' || c == ':') ? -1 : entry_of(&f, c);
        if (k < 0)
            return refused(cmd, &f, c, words, err);
        if (take(cmd, &f, k, longindex, words, handler, user, help, err) != HFR_OK)
            return err->status;
    }
    for (int i = optind; i < n; i++)
        if (handler(user, HFR_CLI_OPERAND, words[i], err) != HFR_OK)
            return err->status;
    return HFR_OK;
}

/* "  -o, --output FILE" */
static int option_label(const HfrCliOption *o, char *out, size_t size)
{
    char s[8] = "    ";
    if (o->short_name)
        snprintf(s, sizeof s, "-%c%s", o->short_name, o->name ? ", " : "");
    return snprintf(out, size, "  %s%s%s%s%s", s, o->name ? "--" : "", o->name ? o->name : "",
                    o->value ? " " : "", o->value ? o->value : "");
}

void hfr_cli_print_help(const HfrCliCommand *cmd, FILE *out)
{
    static Flat f;
    flatten(cmd, &f);
    fprintf(out, "usage: hfr %s %s%s[options]\n%s\n\noptions:\n", cmd->name, cmd->operands,
            cmd->operands[0] ? " " : "", cmd->about);
    const int column = 30;
    for (int k = 0; k < f.count; k++) {
        const HfrCliOption *o = f.opt[k];
        char label[160];
        int len = option_label(o, label, sizeof label);
        fprintf(out, "%s", label);
        if (len + 2 > column)
            fprintf(out, "\n%*s", column, "");
        else
            fprintf(out, "%*s", column - len, "");
        fprintf(out, "%s", o->help);
        if (o->def)
            fprintf(out, " (default: %s)", o->def);
        fputc('\n', out);
    }
    fprintf(out, "\nLong options take their value as --opt VALUE or --opt=VALUE; short flags "
                 "bundle (-qv); -- ends the options.\n"
                 "exit status: 0 done; 2 bad input, or over the memory budget; 3 a file or OS "
                 "error; 4 an OpenCL device error; 5 interrupted\n");
}
