#!/bin/sh
# An example of strainwatch's notify command (README, "Telling someone"): strainwatch
# run calls it once per event, without a shell, with the event in SW_* variables.
# It appends one line per event to a log and, for an alert, writes a critical entry
# to the system log, where the department's monitoring picks it up. Edit to taste:
# an SMS gateway, a chat webhook, a ticket. A non-zero exit is logged by strainwatch
# (and in the night's summary); it does not change run's exit code.
#   notify:
#     command: [/usr/local/bin/notify-duty.sh]
set -u
LOG=${NOTIFY_LOG:-/var/log/strainwatch/notify.log}
mkdir -p "$(dirname "$LOG")"
if [ "$SW_EVENT" = gauge ]; then
  what="gauge $SW_SENSOR needs attention"
else
  what="${SW_OLD_CONDITION:-none} -> $SW_NEW_CONDITION"
fi
printf '%s %s span %s %s: %s (%s reason(s): %s) %s\n' "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$SW_BRIDGE" \
  "$SW_SPAN" "$SW_PERIOD" "$what" "$SW_REASON_COUNT" "$SW_REASONS" "$SW_REPORT" >> "$LOG"
if [ "$SW_EVENT" = condition ] && [ "$SW_NEW_CONDITION" = alert ]; then
  logger -t strainwatch -p user.crit "ALERT $SW_BRIDGE span $SW_SPAN ($SW_PERIOD): $SW_REASONS; report $SW_REPORT"
fi
