/* The option tables and their parser (host/base/cli_options.c): every option of every command
 * is named in its --help, with its default, and is accepted by its parser in both value forms;
 * bundling, `--`, full names and the one-line messages. */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd/cli_args.h"
#include "cmd/commands.h"
#include "test_util.h"

/* What the parser passed on: "id=value" items. */
typedef struct Seen {
    char text[2048];
} Seen;

static HfrStatus record(void *user, int id, const char *value, HfrError *err)
{
    (void)err;
    Seen *s = user;
    size_t n = strlen(s->text);
    snprintf(s->text + n, sizeof s->text - n, "%d=%s;", id, value ? value : "(flag)");
    return HFR_OK;
}

static HfrStatus parse_words(const HfrCliCommand *c, int argc, const char *const *words, Seen *seen,
                             int *help, HfrError *err)
{
    char *argv[16];
    static char buf[16][256];
    for (int i = 0; i < argc; i++)
        argv[i] = strcpy(buf[i], words[i]); /* getopt_long may permute argv */
    seen->text[0] = '\0';
    hfr_error_clear(err);
    return hfr_cli_parse(c, argc, argv, record, seen, help, err);
}

static char *help_text(const HfrCliCommand *c)
{
    char *text = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&text, &size);
    hfr_cli_print_help(c, f);
    fclose(f);
    return text;
}

/* Each option in the help, with its default; and parsed as `--opt v`, `--opt=v` and -c v alike. */
static void check_option(const HfrCliCommand *c, const HfrCliOption *o, const char *help)
{
    char name[96], shortname[8], def[256];
    hfr_cli_option_name(o, name, sizeof name);
    CHECK_STR_CONTAINS(help, name);
    CHECK(o->help && o->help[0]);
    if (o->short_name) {
        snprintf(shortname, sizeof shortname, "-%c", o->short_name);
        CHECK_STR_CONTAINS(help, shortname);
    }
    if (o->def) {
        snprintf(def, sizeof def, "(default: %s)", o->def);
        CHECK_STR_CONTAINS(help, def);
    }
    Seen a, b;
    int h;
    HfrError err;
    char joined[128];
    snprintf(joined, sizeof joined, "%s=7", name);
    const char *spaced[] = {name, "7"}, *eq[] = {joined};
    CHECK(parse_words(c, o->value ? 2 : 1, spaced, &a, &h, &err) == HFR_OK);
    if (o->value && o->name) {
        CHECK(parse_words(c, 1, eq, &b, &h, &err) == HFR_OK);
        CHECK(strcmp(a.text, b.text) == 0);
    }
    char expect[64];
    snprintf(expect, sizeof expect, "%d=%s;", o->id, o->value ? "7" : "(flag)");
    CHECK_STR_CONTAINS(a.text, expect);
}

static void test_every_table(void)
{
    int commands = 0;
    for (int i = 0; hfr_cli_commands[i]; i++, commands++) {
        const HfrCliCommand *c = hfr_cli_commands[i];
        char *help = help_text(c);
        CHECK_STR_CONTAINS(help, "--help");
        CHECK_STR_CONTAINS(help, "exit status:");
        for (int g = 0; g < c->group_count; g++)
            for (int k = 0; k < c->groups[g].count; k++)
                check_option(c, &c->groups[g].options[k], help);
        Seen s;
        int h = 0;
        HfrError err;
        const char *words[] = {"--help"};
        CHECK(parse_words(c, 1, words, &s, &h, &err) == HFR_OK && h == 1);
        CHECK(hfr_cli_find_command(c->name) == c);
        free(help);
    }
    CHECK(commands == 7);
}

static void expect_error(const char *const *words, int n, const char *text)
{
    Seen s;
    int h;
    HfrError err;
    CHECK(parse_words(&hfr_cli_render, n, words, &s, &h, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, text);
    CHECK(!strchr(err.message, '\n'));
}

static void test_forms_and_errors(void)
{
    Seen s;
    int h;
    HfrError err;
    const char *bundled[] = {"scene.json", "-qv", "-ox.png", "--", "-not-an-option"};
    CHECK(parse_words(&hfr_cli_render, 5, bundled, &s, &h, &err) == HFR_OK);
    char expect[256];
    snprintf(expect, sizeof expect, "%d=(flag);%d=(flag);%d=x.png;%d=scene.json;%d=-not-an-option;",
             HFR_OPT_QUIET, HFR_OPT_VERBOSE, HFR_OPT_OUTPUT, HFR_CLI_OPERAND, HFR_CLI_OPERAND);
    CHECK_STR_CONTAINS(s.text, expect);
    const char *negative[] = {"--steps", "-5"}; /* a number, not an option: the field says */
    CHECK(parse_words(&hfr_cli_render, 2, negative, &s, &h, &err) == HFR_OK);
    const char *w1[] = {"s.json", "--width", "-o", "x.png"};
    expect_error(w1, 4, "render: --width needs a value, got the option -o");
    const char *w2[] = {"s.json", "--width"};
    expect_error(w2, 2, "render: --width needs a value");
    const char *w3[] = {"s.json", "-o"};
    expect_error(w3, 2, "render: -o needs a value");
    const char *w4[] = {"s.json", "--wid", "3"};
    expect_error(w4, 3, "render: unknown option --wid");
    const char *w5[] = {"s.json", "--quiet=1"};
    expect_error(w5, 2, "render: --quiet takes no value");
    const char *w6[] = {"s.json", "-qz"};
    expect_error(w6, 2, "render: unknown option -z");
    const char *w7[] = {"s.json", "--bogus=3"};
    expect_error(w7, 2, "render: unknown option --bogus (see hfr render --help)");
}

int main(void)
{
    test_every_table();
    test_forms_and_errors();
    return test_report("test_cli_options");
}
