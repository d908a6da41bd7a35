/* Shared by the pipeline's stages, not part of its API (sw_pipeline.h). */
#ifndef SW_PIPELINE_PRIVATE_H
#define SW_PIPELINE_PRIVATE_H

#include "sw_pipeline.h"

/* What a stage works on, set up in one order and torn down in one place: the
 * configuration (the caller's, or loaded from a path or the built-in preset), and as
 * asked, the train library, the bridge model and the design-code table. */
typedef struct pl_setup {
  const sw_config_t *cfg; /* the caller's or own */
  sw_config_t *own;       /* loaded here (NULL when the caller gave one) */
  sw_train_library_t *lib;
  sw_bridge_model_t *model;
  sw_code_table_t *codes;
  sw_sn_table_t *sn; /* the S-N curves of assets/codes/fatigue-sn.yaml, with the codes */
} pl_setup_t;

enum { PL_TRAINS = 1u, PL_MODEL = 2u, PL_CODES = 4u };

/* Fills s: cfg when not NULL, else the configuration at config_path (NULL: the
 * built-in preset); then the parts of `what` (PL_*), in the order trains, model,
 * codes. On failure the parts made so far stay in s for pl_setup_close. */
sw_status_t pl_setup_open(sw_ctx_t *ctx, pl_setup_t *s, const sw_config_t *cfg, const char *config_path,
                          unsigned what);
/* Opens the archive at path for reading what is in it: SW_ENOINPUT "PATH: no such
 * archive (ingest creates it)" when there is no file, and none is created. */
sw_status_t pl_archive_open_existing(sw_ctx_t *ctx, const char *path, sw_archive_t **a);

/* Destroys what pl_setup_open made (not the caller's configuration). */
void pl_setup_close(pl_setup_t *s);

#endif
