/* Which technique parameters a technique reads, derived from the traits of the technique table
 * (hfr_technique_table.h), so that a parameter given to a technique that ignores it is said,
 * not silently dropped: render warns (scene_warnings.h), compare refuses (compare_applies.h). */
#ifndef HFR_TECHNIQUE_PARAMS_H
#define HFR_TECHNIQUE_PARAMS_H

#include <stddef.h>

#include "scene/scene.h"

typedef struct HfrTechniqueParam {
    const char *field; /* the scene field under "technique" */
    const char *flag;  /* the command-line shorthand for it */
    hfr_uint trait;    /* HFR_TRAIT_*: the techniques with it read the field */
} HfrTechniqueParam;

/* The parameter of scene field "technique.FIELD" or of flag "--flag"; NULL for any other. */
const HfrTechniqueParam *hfr_technique_param_by_field(const char *field, size_t len);
const HfrTechniqueParam *hfr_technique_param_by_flag(const char *flag);
/* 1 when technique id reads parameter p. */
int hfr_technique_param_used(const HfrTechniqueParam *p, HfrTechniqueId id);
/* "steep, pom, relief": the techniques that read p, in table order. */
void hfr_technique_param_users(const HfrTechniqueParam *p, char *out, size_t size);

#endif
