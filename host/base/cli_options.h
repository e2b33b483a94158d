/* One option parser for every command: a command is a table of options, from which both
 * getopt_long's arguments and the command's --help are made, so the help names exactly what
 * the parser accepts (docs/decisions.md, "One option table a command"). */
#ifndef HFR_CLI_OPTIONS_H
#define HFR_CLI_OPTIONS_H

#include <stdio.h>

#include "base/error.h"

/* One option. id is the command's own; HFR_CLI_HELP is every command's --help. */
typedef struct HfrCliOption {
    const char *name;  /* long name without the dashes: "width" */
    char short_name;   /* 'o', or 0 */
    const char *value; /* the value's placeholder in the help ("W"); NULL for a flag */
    const char *help;  /* what it does, one line */
    const char *def;   /* its default, for the help; NULL when there is none to say */
    int id;
} HfrCliOption;

enum { HFR_CLI_HELP = -1 };

/* A command's options, in groups (a group can be shared: render's scene options are grid's). */
#define HFR_CLI_MAX_GROUPS 3
typedef struct HfrCliGroup {
    const HfrCliOption *options;
    int count;
} HfrCliGroup;

typedef struct HfrCliCommand {
    const char *name;     /* "render" */
    const char *operands; /* "SCENE" */
    const char *about;    /* what the command does, one or more lines */
    HfrCliGroup groups[HFR_CLI_MAX_GROUPS];
    int group_count;
} HfrCliCommand;

#define HFR_CLI_GROUP(table) {(table), (int)(sizeof(table) / sizeof((table)[0]))}

/* Called for each option in order (value NULL for a flag) and for each operand (id
 * HFR_CLI_OPERAND). --help sets *help and is not passed on. */
enum { HFR_CLI_OPERAND = -2 };
typedef HfrStatus (*HfrCliHandler)(void *user, int id, const char *value, HfrError *err);

/* Parses argv (the words after the command's name) with getopt_long: `--opt value`,
 * `--opt=value`, bundled short flags, `--` ends the options, operands anywhere. Errors are one
 * line naming the command and the option; long options must be spelt in full. */
HfrStatus hfr_cli_parse(const HfrCliCommand *cmd, int argc, char **argv, HfrCliHandler handler,
                        void *user, int *help, HfrError *err);

/* The command's --help: usage, about, every option with what it does and its default, the
 * exit statuses. */
void hfr_cli_print_help(const HfrCliCommand *cmd, FILE *out);

/* The option a table entry is, for messages: "--width" (or "-o" for a short-only one). */
const char *hfr_cli_option_name(const HfrCliOption *o, char *buf, size_t size);

#endif
