/* Telling someone (issue 24): the configuration's notify command run, and mail sent
 * through the system's sendmail, when a span's condition changes or a gauge needs
 * attention. The command is run without a shell (fork and exec of its argv, found
 * on PATH), with the event in environment variables, stdin from /dev/null and its
 * output on stderr (run's stdout carries the paths written); it is killed after the
 * timeout. Whatever it comes to is logged and recorded, never a failure of run. What
 * was told is kept in the archive's notifications table, so a rerun tells nobody
 * twice. */
#define _GNU_SOURCE /* execvpe */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "pipeline-private.h"

extern char **environ;

#define NOTIFY_PATH_MAX 4600
/* how often a running command is looked at for its end (s) */
#define NOTIFY_POLL_S 0.01

static const char *kind_name(sw_notify_on_t k) { return k == SW_NOTIFY_ON_GAUGE ? "gauge" : "condition"; }

/* The environment of the command: ours without any SW_* variable, then the event's. */
typedef struct notify_env {
  char **v;
  size_t n, cap;
} notify_env_t;

static bool env_add(notify_env_t *e, const char *name, const char *value) {
  if (e->n + 2 > e->cap) {
    size_t cap = e->cap ? 2 * e->cap : 64;
    char **p = realloc(e->v, cap * sizeof *p);
    if (!p) return false;
    e->v = p, e->cap = cap;
  }
  size_t len = strlen(name) + strlen(value) + 2;
  char *s = malloc(len);
  if (!s) return false;
  snprintf(s, len, "%s=%s", name, value);
  /* one line: a reason never breaks it */
  for (char *c = s; *c; c++)
    if (*c == '\n' || *c == '\r') *c = ' ';
  e->v[e->n++] = s;
  e->v[e->n] = NULL;
  return true;
}

static void env_free(notify_env_t *e) {
  for (size_t i = 0; i < e->n; i++)
    free(e->v[i]);
  free(e->v);
  memset(e, 0, sizeof *e);
}

/* The reasons counted: items of the '; '-separated list. */
static size_t reason_count(const char *r) {
  if (!r || !*r) return 0;
  size_t n = 1;
  for (const char *p = r; (p = strstr(p, "; ")); p += 2)
    n++;
  return n;
}

static bool env_build(notify_env_t *e, const sw_notify_event_t *ev) {
  bool ok = true;
  for (char **p = environ; ok && p && *p; p++) {
    if (strncmp(*p, "SW_", 3) == 0) continue;
    const char *eq = strchr(*p, '=');
    if (!eq) continue;
    char name[256];
    size_t k = (size_t)(eq - *p);
    if (k >= sizeof name) continue;
    memcpy(name, *p, k);
    name[k] = '\0';
    ok = env_add(e, name, eq + 1);
  }
  char span[16], count[24];
  snprintf(span, sizeof span, "%u", ev->span);
  snprintf(count, sizeof count, "%zu", reason_count(ev->reasons));
  const char *pairs[][2] = {{"SW_EVENT", kind_name(ev->kind)},
                            {"SW_BRIDGE", ev->bridge},
                            {"SW_SPAN", span},
                            {"SW_PERIOD", ev->period},
                            {"SW_OLD_CONDITION", ev->old_condition ? ev->old_condition : ""},
                            {"SW_NEW_CONDITION", ev->new_condition ? ev->new_condition : ""},
                            {"SW_SENSOR", ev->sensor ? ev->sensor : ""},
                            {"SW_REASONS", ev->reasons ? ev->reasons : ""},
                            {"SW_REASON_COUNT", count},
                            {"SW_REPORT", ev->report_pdf ? ev->report_pdf : ""},
                            {"SW_ASSESSMENT", ev->assessment_json ? ev->assessment_json : ""}};
  for (size_t i = 0; ok && i < sizeof pairs / sizeof pairs[0]; i++)
    ok = env_add(e, pairs[i][0], pairs[i][1]);
  return ok;
}

static double mono_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* What a child came to: its exit status (-1: none), and in words. */
typedef struct child_result {
  int exit_status;
  char text[160];
} child_result_t;

/* Runs argv (found on PATH) with envp, stdin from in_fd (-1: /dev/null), stdout
 * onto stderr, in a process group of its own that is killed after timeout_s. */
static void run_child(char *const *argv, char *const *envp, int in_fd, double timeout_s, child_result_t *r) {
  r->exit_status = -1;
  int ep[2];
  if (pipe(ep) != 0) {
    snprintf(r->text, sizeof r->text, "cannot start: %s", strerror(errno));
    return;
  }
  fcntl(ep[0], F_SETFD, FD_CLOEXEC);
  fcntl(ep[1], F_SETFD, FD_CLOEXEC);
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0) {
    snprintf(r->text, sizeof r->text, "cannot start: %s", strerror(errno));
    close(ep[0]), close(ep[1]);
    return;
  }
  if (pid == 0) {
    /* only async-signal-safe calls until exec */
    close(ep[0]);
    setpgid(0, 0);
    int in = in_fd >= 0 ? in_fd : open("/dev/null", O_RDONLY);
    if (in >= 0 && in != 0) dup2(in, 0);
    dup2(2, 1);
    signal(SIGPIPE, SIG_DFL);
    execvpe(argv[0], argv, envp);
    int e = errno;
    ssize_t w = write(ep[1], &e, sizeof e);
    (void)w;
    _exit(127);
  }
  close(ep[1]);
  int e = 0;
  ssize_t got;
  do
    got = read(ep[0], &e, sizeof e);
  while (got < 0 && errno == EINTR);
  close(ep[0]);
  int status = 0;
  if (got == (ssize_t)sizeof e) {
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    snprintf(r->text, sizeof r->text, "%s: %s", e == ENOENT ? "not found" : "cannot run", strerror(e));
    return;
  }
  double deadline = mono_s() + timeout_s;
  bool timed_out = false;
  for (;;) {
    pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) {
      snprintf(r->text, sizeof r->text, "lost: %s", strerror(errno));
      return;
    }
    if (mono_s() >= deadline) {
      kill(-pid, SIGKILL);
      kill(pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      timed_out = true;
      break;
    }
    struct timespec ts = {0, (long)(NOTIFY_POLL_S * 1e9)};
    nanosleep(&ts, NULL);
  }
  if (timed_out) {
    snprintf(r->text, sizeof r->text, "timed out after %g s (killed)", timeout_s);
  } else if (WIFEXITED(status)) {
    r->exit_status = WEXITSTATUS(status);
    snprintf(r->text, sizeof r->text, "exit %d", r->exit_status);
  } else if (WIFSIGNALED(status)) {
    snprintf(r->text, sizeof r->text, "killed by signal %d", WTERMSIG(status));
  } else {
    snprintf(r->text, sizeof r->text, "ended with status %d", status);
  }
}

/* The mail of an event: headers (To, From, Subject naming bridge, span, period and
 * the new condition or the gauge), then the reasons and the paths, into f. */
static void mail_write(FILE *f, const sw_cfg_mail_t *m, const sw_notify_event_t *ev) {
  fputs("To: ", f);
  for (unsigned i = 0; i < m->to_count; i++)
    fprintf(f, "%s%s", i ? ", " : "", m->to[i]);
  fputc('\n', f);
  if (m->from) fprintf(f, "From: %s\n", m->from);
  if (ev->kind == SW_NOTIFY_ON_GAUGE)
    fprintf(f, "Subject: strainwatch: %s span %u %s: gauge %s needs attention\n", ev->bridge, ev->span,
            ev->period, ev->sensor ? ev->sensor : "?");
  else
    fprintf(f, "Subject: strainwatch: %s span %u %s: %s\n", ev->bridge, ev->span, ev->period,
            ev->new_condition);
  fputs("MIME-Version: 1.0\nContent-Type: text/plain; charset=UTF-8\nContent-Transfer-Encoding: 8bit\n"
        "Auto-Submitted: auto-generated\n\n",
        f);
  if (ev->kind == SW_NOTIFY_ON_GAUGE)
    fprintf(f, "Bridge %s, span %u, period %s: gauge %s needs attention.\n", ev->bridge, ev->span, ev->period,
            ev->sensor ? ev->sensor : "?");
  else
    fprintf(f, "Bridge %s, span %u, period %s: the condition is now %s (before: %s).\n", ev->bridge, ev->span,
            ev->period, ev->new_condition,
            ev->old_condition && *ev->old_condition ? ev->old_condition : "none, the first assessment");
  fputs("\nReasons:\n", f);
  const char *r = ev->reasons && *ev->reasons ? ev->reasons : "(none given)";
  while (*r) {
    const char *sep = strstr(r, "; ");
    size_t k = sep ? (size_t)(sep - r) : strlen(r);
    fprintf(f, "- %.*s\n", (int)k, r);
    r += k + (sep ? 2 : 0);
  }
  fprintf(f, "\nReport: %s\nAssessment: %s\n\n-- \nstrainwatch %s\n", ev->report_pdf ? ev->report_pdf : "",
          ev->assessment_json ? ev->assessment_json : "", sw_version());
}

/* Sends the mail of ev through sendmail -t -oi, the message on its stdin. */
static void mail_send(const sw_cfg_notify_t *cfg, const sw_notify_event_t *ev, char *const *envp,
                      child_result_t *r) {
  FILE *f = tmpfile();
  if (!f) {
    r->exit_status = -1;
    snprintf(r->text, sizeof r->text, "cannot make the message: %s", strerror(errno));
    return;
  }
  mail_write(f, &cfg->mail, ev);
  if (fflush(f) != 0 || ferror(f)) {
    r->exit_status = -1;
    snprintf(r->text, sizeof r->text, "cannot write the message: %s", strerror(errno));
    fclose(f);
    return;
  }
  rewind(f);
  char *argv[] = {cfg->mail.sendmail, "-t", "-oi", NULL};
  run_child(argv, envp, fileno(f), cfg->timeout_s, r);
  fclose(f);
}

static json_t *result_json(const child_result_t *r) {
  return json_pack("{s:s, s:o}", "result", r->text, "exit_status",
                   r->exit_status >= 0 ? json_integer(r->exit_status) : json_null());
}

static bool told(const sw_cfg_notify_t *cfg) { return cfg && (cfg->command_count || cfg->mail.to_count); }

/* A failure of the command or the mail: logged, and in the summary's errors. */
static void failed(sw_ctx_t *ctx, sw_notifier_t *n, const sw_notify_event_t *ev, const char *what,
                   const char *how) {
  char msg[512];
  snprintf(msg, sizeof msg, "bridge %s, span %u, period %s: the notify %s failed (%s event): %s", ev->bridge,
           ev->span, ev->period, what, kind_name(ev->kind), how);
  sw_log(ctx, SW_LOG_ERROR, "%s", msg);
  if (n->errors) json_array_append_new(n->errors, pl_json_text(msg));
  n->failed++;
}

sw_status_t sw_notify_event(sw_ctx_t *ctx, sw_notifier_t *n, const sw_notify_event_t *ev) {
  const sw_cfg_notify_t *cfg = n->cfg;
  if (!told(cfg) || !sw_config_notify_on(cfg, ev->kind)) return SW_OK;
  char pdf[NOTIFY_PATH_MAX], js[NOTIFY_PATH_MAX];
  sw_notify_event_t e = *ev;
  if (!e.report_pdf && n->out_dir) {
    snprintf(pdf, sizeof pdf, "%s/%s/span-%u/%s/report.pdf", n->out_dir, e.bridge, e.span, e.period);
    e.report_pdf = pdf;
  }
  if (!e.assessment_json && n->out_dir) {
    snprintf(js, sizeof js, "%s/%s/span-%u/%s/assessment.json", n->out_dir, e.bridge, e.span, e.period);
    e.assessment_json = js;
  }
  notify_env_t env = {0};
  if (!env_build(&env, &e)) {
    env_free(&env);
    return sw_fail(ctx, SW_ENOMEM, "out of memory");
  }
  child_result_t cr = {-1, ""}, mr = {-1, ""};
  if (cfg->command_count) {
    /* argv as exec wants it: NULL-terminated */
    char **argv = calloc(cfg->command_count + 1, sizeof *argv);
    if (!argv) {
      env_free(&env);
      return sw_fail(ctx, SW_ENOMEM, "out of memory");
    }
    memcpy(argv, cfg->command, cfg->command_count * sizeof *argv);
    run_child(argv, env.v, -1, cfg->timeout_s, &cr);
    free(argv);
    if (cr.exit_status != 0) failed(ctx, n, &e, "command", cr.text);
  }
  if (cfg->mail.to_count) {
    mail_send(cfg, &e, env.v, &mr);
    if (mr.exit_status != 0) failed(ctx, n, &e, "mail", mr.text);
  }
  env_free(&env);
  n->sent++;
  if (n->notified) {
    json_t *o = json_pack("{s:s, s:s, s:I, s:s}", "event", kind_name(e.kind), "bridge", e.bridge, "span",
                          (json_int_t)e.span, "period", e.period);
    if (o && e.kind == SW_NOTIFY_ON_GAUGE)
      json_object_set_new(o, "sensor", json_string(e.sensor ? e.sensor : ""));
    if (o && e.kind == SW_NOTIFY_ON_CONDITION) {
      json_object_set_new(o, "old_condition", json_string(e.old_condition ? e.old_condition : ""));
      json_object_set_new(o, "new_condition", json_string(e.new_condition ? e.new_condition : ""));
    }
    if (o) {
      json_object_set_new(o, "command", cfg->command_count ? result_json(&cr) : json_null());
      json_object_set_new(o, "mail", cfg->mail.to_count ? result_json(&mr) : json_null());
      json_array_append_new(n->notified, o);
    }
  }
  sw_notification_t row = {kind_name(e.kind), e.bridge,        e.span,    e.period, e.sensor,
                           e.old_condition,   e.new_condition, e.reasons, cr.text,  mr.text};
  return n->archive ? sw_archive_put_notification(ctx, n->archive, &row) : SW_OK;
}

sw_status_t sw_notify_condition(sw_ctx_t *ctx, sw_notifier_t *n, const char *bridge, unsigned span,
                                const char *period, const char *new_condition, const char *reasons,
                                bool *changed, char *old_condition, size_t old_len) {
  *changed = false;
  if (old_len) old_condition[0] = '\0';
  bool found = false;
  char old[16] = "", prev[SW_ID_MAX];
  /* what was last told about this period, else the period before's condition */
  sw_status_t st = n->archive ? sw_archive_notified(ctx, n->archive, "condition", bridge, span, period, NULL,
                                                    &found, old, sizeof old)
                              : SW_OK;
  if (st == SW_OK && !found && n->archive)
    st = sw_archive_previous_condition(ctx, n->archive, bridge, span, period, &found, prev, sizeof prev, old,
                                       sizeof old);
  if (st) return st;
  if (old_len) snprintf(old_condition, old_len, "%s", old);
  /* the first assessment of a span is a change unless it is good */
  *changed = found ? strcmp(old, new_condition) != 0 : strcmp(new_condition, "good") != 0;
  if (!*changed) return SW_OK;
  sw_notify_event_t ev = {.kind = SW_NOTIFY_ON_CONDITION,
                          .bridge = bridge,
                          .span = span,
                          .period = period,
                          .old_condition = old,
                          .new_condition = new_condition,
                          .reasons = reasons};
  return sw_notify_event(ctx, n, &ev);
}

sw_status_t sw_notify_gauge(sw_ctx_t *ctx, sw_notifier_t *n, const char *bridge, unsigned span,
                            const char *period, const char *sensor, const char *reasons) {
  if (!told(n->cfg) || !sw_config_notify_on(n->cfg, SW_NOTIFY_ON_GAUGE)) return SW_OK;
  bool found = false;
  char cond[16];
  sw_status_t st = n->archive ? sw_archive_notified(ctx, n->archive, "gauge", bridge, span, period, sensor,
                                                    &found, cond, sizeof cond)
                              : SW_OK;
  if (st || found) return st;
  sw_notify_event_t ev = {.kind = SW_NOTIFY_ON_GAUGE,
                          .bridge = bridge,
                          .span = span,
                          .period = period,
                          .sensor = sensor,
                          .reasons = reasons};
  return sw_notify_event(ctx, n, &ev);
}
