/* Telling someone (issue 24) with fake events, no assessment: a gauge needing
 * attention told once per gauge and period with its variables; the events a
 * configuration leaves out not told; a command that fails, is not found or
 * outlives its timeout logged and counted, never a failure; the mail through a
 * sendmail stand-in with its headers and body; a condition compared with what was
 * told about the period before. The command is a small sh script written here that
 * records its environment, one file a call. */
#include <dirent.h>
#include <jansson.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "sw_pipeline.h"

static char root[64];

static void write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  if (f) fputs(text, f), fclose(f);
  chmod(path, 0755);
}

static char *read_file(const char *path) {
  FILE *f = fopen(path, "r");
  if (!f) return NULL;
  char *b = calloc(1, 65536);
  if (b) fread(b, 1, 65535, f);
  fclose(f);
  return b;
}

/* Files in dir whose name starts with prefix. */
static size_t count_files(const char *dir, const char *prefix) {
  DIR *d = opendir(dir);
  size_t n = 0;
  for (struct dirent *e; d && (e = readdir(d));)
    if (strncmp(e->d_name, prefix, strlen(prefix)) == 0) n++;
  if (d) closedir(d);
  return n;
}

/* The value of NAME in a recorded environment ("NAME=value" lines), in buf. */
static const char *env_value(const char *rec, const char *name, char *buf, size_t n) {
  char key[64];
  snprintf(key, sizeof key, "\n%s=", name);
  const char *p = rec ? strstr(rec, key) : NULL;
  if (!p) return NULL;
  p += strlen(key);
  size_t k = strcspn(p, "\n");
  snprintf(buf, n, "%.*s", (int)k, p);
  return buf;
}

static void gauge_events(sw_ctx_t *ctx, sw_archive_t *a, char *const *cmd, unsigned n_cmd) {
  sw_notify_on_t both[] = {SW_NOTIFY_ON_CONDITION, SW_NOTIFY_ON_GAUGE};
  sw_cfg_notify_t cfg = {
      .command = (char **)cmd, .command_count = n_cmd, .events = both, .events_count = 2, .timeout_s = 20};
  json_t *notified = json_array(), *errors = json_array();
  sw_notifier_t nt = {&cfg, a, "out", notified, errors, 0, 0};
  const char *why = "offset drifted 52 ue a month; noise 3.1 times the baseline's";
  CHECK(sw_notify_gauge(ctx, &nt, "test-bridge", 2, "2026-11", "S16", why) == SW_OK);
  CHECK(count_files(root, "call-") == 1);
  char p[128], v[256];
  snprintf(p, sizeof p, "%s/call-1.env", root);
  char *rec = read_file(p);
  CHECK_STR(env_value(rec, "SW_EVENT", v, sizeof v), "gauge");
  CHECK_STR(env_value(rec, "SW_BRIDGE", v, sizeof v), "test-bridge");
  CHECK_STR(env_value(rec, "SW_SPAN", v, sizeof v), "2");
  CHECK_STR(env_value(rec, "SW_PERIOD", v, sizeof v), "2026-11");
  CHECK_STR(env_value(rec, "SW_SENSOR", v, sizeof v), "S16");
  CHECK_STR(env_value(rec, "SW_REASONS", v, sizeof v), why);
  CHECK_STR(env_value(rec, "SW_REASON_COUNT", v, sizeof v), "2");
  CHECK_STR(env_value(rec, "SW_OLD_CONDITION", v, sizeof v), "");
  CHECK_STR(env_value(rec, "SW_REPORT", v, sizeof v), "out/test-bridge/span-2/2026-11/report.pdf");
  CHECK_STR(env_value(rec, "SW_ASSESSMENT", v, sizeof v), "out/test-bridge/span-2/2026-11/assessment.json");
  /* an SW_ variable of our own environment does not reach the command */
  CHECK(env_value(rec, "SW_STALE", v, sizeof v) == NULL);
  free(rec);
  CHECK(nt.sent == 1 && nt.failed == 0 && json_array_size(errors) == 0);
  const json_t *o = json_array_get(notified, 0);
  CHECK_STR(json_string_value(json_object_get(o, "sensor")), "S16");
  CHECK(json_integer_value(json_object_get(json_object_get(o, "command"), "exit_status")) == 0);
  CHECK(json_is_null(json_object_get(o, "mail")));
  /* the same gauge and period again: told already; another gauge, another period: told */
  CHECK(sw_notify_gauge(ctx, &nt, "test-bridge", 2, "2026-11", "S16", why) == SW_OK);
  CHECK(count_files(root, "call-") == 1);
  CHECK(sw_notify_gauge(ctx, &nt, "test-bridge", 2, "2026-11", "S10", "offset drift") == SW_OK);
  CHECK(sw_notify_gauge(ctx, &nt, "test-bridge", 2, "2026-12", "S16", why) == SW_OK);
  CHECK(count_files(root, "call-") == 3);
  CHECK(nt.sent == 3);
  /* a configuration telling about condition changes only */
  sw_notify_on_t cond[] = {SW_NOTIFY_ON_CONDITION};
  cfg.events = cond, cfg.events_count = 1;
  CHECK(sw_notify_gauge(ctx, &nt, "test-bridge", 2, "2027-01", "S16", why) == SW_OK);
  CHECK(count_files(root, "call-") == 3);
  json_decref(notified), json_decref(errors);
}

/* Commands that fail: what they came to, logged and counted, the call still OK. */
static void failures(sw_ctx_t *ctx, sw_archive_t *a) {
  sw_notify_on_t both[] = {SW_NOTIFY_ON_CONDITION, SW_NOTIFY_ON_GAUGE};
  char exit3[] = "exit 3", sh[] = "sh", c[] = "-c", missing[] = "/nonexistent/strainwatch-notify";
  char sleeper[] = "sleep", ten[] = "10";
  char *cmd3[] = {sh, c, exit3}, *cmdm[] = {missing}, *cmds[] = {sleeper, ten};
  struct {
    char **argv;
    unsigned n;
    double timeout_s;
    const char *result;
  } t[] = {{cmd3, 3, 20, "exit 3"}, {cmdm, 1, 20, "not found"}, {cmds, 2, 0.3, "timed out after 0.3 s"}};
  for (size_t k = 0; k < 3; k++) {
    sw_cfg_notify_t cfg = {.command = t[k].argv,
                           .command_count = t[k].n,
                           .events = both,
                           .events_count = 2,
                           .timeout_s = t[k].timeout_s};
    json_t *notified = json_array(), *errors = json_array();
    sw_notifier_t nt = {&cfg, a, "out", notified, errors, 0, 0};
    char sensor[16];
    snprintf(sensor, sizeof sensor, "F%zu", k);
    FILE *log = ctx->log;
    ctx->log = fopen("/dev/null", "w");
    CHECK(sw_notify_gauge(ctx, &nt, "test-bridge", 1, "2026-11", sensor, "noise") == SW_OK);
    fclose(ctx->log);
    ctx->log = log;
    CHECK(nt.sent == 1 && nt.failed == 1);
    const char *res =
        json_string_value(json_object_get(json_object_get(json_array_get(notified, 0), "command"), "result"));
    CHECK_CONTAINS(res, t[k].result);
    CHECK_CONTAINS(json_string_value(json_array_get(errors, 0)), t[k].result);
    CHECK_CONTAINS(json_string_value(json_array_get(errors, 0)), "period 2026-11: the notify command failed");
    /* told about (and not again): the row records what the command came to */
    bool found = false;
    char cond[16];
    CHECK(sw_archive_notified(ctx, a, "gauge", "test-bridge", 1, "2026-11", sensor, &found, cond,
                              sizeof cond) == SW_OK);
    CHECK(found);
    json_decref(notified), json_decref(errors);
  }
}

/* The mail through a stand-in that records its arguments and its stdin. */
static void mail(sw_ctx_t *ctx, sw_archive_t *a) {
  char sm[128], to1[] = "duty@example.org", to2[] = "bridges@example.org", from[] = "strainwatch@example.org";
  snprintf(sm, sizeof sm, "%s/sendmail", root);
  char script[512];
  snprintf(script, sizeof script, "#!/bin/sh\necho \"$@\" > %s/mail.args\ncat > %s/mail.txt\n", root, root);
  write_file(sm, script);
  char *to[] = {to1, to2};
  sw_notify_on_t both[] = {SW_NOTIFY_ON_CONDITION, SW_NOTIFY_ON_GAUGE};
  sw_cfg_notify_t cfg = {.events = both,
                         .events_count = 2,
                         .timeout_s = 20,
                         .mail = {.to = to, .to_count = 2, .from = from, .sendmail = sm}};
  json_t *notified = json_array(), *errors = json_array();
  sw_notifier_t nt = {&cfg, a, "out", notified, errors, 0, 0};
  sw_notify_event_t ev = {.kind = SW_NOTIFY_ON_CONDITION,
                          .bridge = "test-bridge",
                          .span = 3,
                          .period = "2026-11",
                          .old_condition = "good",
                          .new_condition = "alert",
                          .reasons =
                              "degradation degree 31.0 % reaches the alert level 25 %; first frequency "
                              "dropped 0.61 % (z -4.2)"};
  CHECK(sw_notify_event(ctx, &nt, &ev) == SW_OK);
  CHECK(nt.sent == 1 && nt.failed == 0);
  char p[128];
  snprintf(p, sizeof p, "%s/mail.args", root);
  char *args = read_file(p);
  CHECK_STR(args, "-t -oi\n");
  snprintf(p, sizeof p, "%s/mail.txt", root);
  char *m = read_file(p);
  CHECK(m && strncmp(m, "To: duty@example.org, bridges@example.org\n", 42) == 0);
  CHECK_CONTAINS(m, "\nFrom: strainwatch@example.org\n");
  CHECK_CONTAINS(m, "\nSubject: strainwatch: test-bridge span 3 2026-11: alert\n");
  /* the headers end at the first empty line; the reasons one a line, the paths after */
  const char *body = m ? strstr(m, "\n\n") : NULL;
  CHECK(body != NULL);
  CHECK_CONTAINS(body, "the condition is now alert (before: good)");
  CHECK_CONTAINS(body,
                 "\n- degradation degree 31.0 % reaches the alert level 25 %\n- first frequency dropped");
  CHECK_CONTAINS(body, "\nReport: out/test-bridge/span-3/2026-11/report.pdf\n");
  CHECK_CONTAINS(body, "\nAssessment: out/test-bridge/span-3/2026-11/assessment.json\n");
  free(args), free(m);
  const json_t *o = json_array_get(notified, 0);
  CHECK(json_is_null(json_object_get(o, "command")));
  CHECK(json_integer_value(json_object_get(json_object_get(o, "mail"), "exit_status")) == 0);
  /* what was told about this period is what the next assessment of it is compared with */
  bool changed = true;
  char old[16];
  CHECK(sw_notify_condition(ctx, &nt, "test-bridge", 3, "2026-11", "alert", "", &changed, old, sizeof old) ==
        SW_OK);
  CHECK(!changed);
  CHECK_STR(old, "alert");
  CHECK(nt.sent == 1);
  /* a span never assessed before: a first assessment that is good is no change; watch is one */
  CHECK(sw_notify_condition(ctx, &nt, "test-bridge", 4, "2026-11", "good", "", &changed, old, sizeof old) ==
        SW_OK);
  CHECK(!changed && old[0] == '\0');
  CHECK(sw_notify_condition(ctx, &nt, "test-bridge", 4, "2026-11", "watch", "x", &changed, old, sizeof old) ==
        SW_OK);
  CHECK(changed);
  CHECK(nt.sent == 2);
  json_decref(notified), json_decref(errors);
}

int main(void) {
  snprintf(root, sizeof root, "/tmp/sw-test-notify-XXXXXX");
  if (!mkdtemp(root)) return 1;
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  setenv("SW_STALE", "from the caller", 1);
  char rec[512], db[128];
  snprintf(rec, sizeof rec, "%s/rec.sh", root);
  snprintf(db, sizeof db, "%s/a.db", root);
  char script[512];
  snprintf(script, sizeof script,
           "#!/bin/sh\nn=$(ls %s | grep -c '^call-')\nenv | grep '^SW_' | sort | sed '1s/^/\\n/' > "
           "%s/call-$((n + 1)).env\n",
           root, root);
  write_file(rec, script);
  sw_archive_t *a = NULL;
  if (CHECK_SETUP(sw_archive_open(&ctx, db, &a), ctx.msg)) {
    char *cmd[] = {rec};
    gauge_events(&ctx, a, cmd, 1);
    failures(&ctx, a);
    mail(&ctx, a);
  }
  sw_archive_close(a);
  snprintf(db, sizeof db, "%s/a.db-wal", root);
  remove(db);
  snprintf(db, sizeof db, "%s/a.db-shm", root);
  remove(db);
  check_remove_dir(root);
  return check_summary();
}
