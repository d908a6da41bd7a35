# Sourced by the shell tests (after harness.sh): browser_check ROOT SHOTS drives
# Debian's headless Chromium over the static site in ROOT from file:// — the line's
# index.html loads with no console message and its script runs (the sort buttons and
# the row count appear); a copy of the page with a test script appended types
# "alert" into the filter and sorts by span twice, and the rows shown are read back
# from the DOM; screenshots of the line index, a span page and a span-period page at
# a desktop width (1280 px) and a phone's (390 px) are kept in SHOTS for a person to
# look at. Counts its checks with `check`.
browser_check() {
  root=$1
  shots=$2
  mkdir -p "$shots"
  if ! command -v chromium > /dev/null 2>&1; then
    bad "browser: chromium is not installed (scripts/setup.sh installs it)"
    return
  fi
  # its own profile and no first-run work, a time limit per page
  prof="$T/chromium-profile"
  cr() { timeout 120 chromium --headless --disable-gpu --no-sandbox --no-first-run --user-data-dir="$prof" \
    --hide-scrollbars --enable-logging=stderr --v=0 "$@"; }
  cr --dump-dom "file://$root/index.html" > "$T/dom" 2> "$T/dom.err"
  check '[ -s "$T/dom" ] && grep -q "<th scope=\"col\"><button type=\"button\">" "$T/dom" &&
         grep -Eq "<output id=\"shown\"[^>]*>[0-9]+ of [0-9]+ rows shown</output>" "$T/dom"' \
    "browser: the line index's script ran (sort buttons, the row count): $(grep -o '<output[^<]*</output>' "$T/dom")"
  check '! grep -E "CONSOLE|Uncaught|Failed to load|ERR_FILE_NOT_FOUND" "$T/dom.err"' \
    "browser: no console message, no failed request: $(grep -E "CONSOLE|Uncaught|Failed|ERR_" "$T/dom.err" | head -3)"
  # the filter and the sort, driven by a script appended to a copy of the page
  sed 's|</body>|<script>\
(function () {\
  var q = document.querySelector("#filter input"), rows = document.getElementById("spans").tBodies[0].rows;\
  function shown() { var n = 0; for (var i = 0; i < rows.length; i++) if (!rows[i].hidden) n++; return n; }\
  var all = shown();\
  q.value = "alert"; q.dispatchEvent(new Event("input"));\
  var alerts = shown();\
  q.value = ""; q.dispatchEvent(new Event("input"));\
  var b = document.querySelectorAll("#spans thead button")[1];\
  function spans() { var s = []; for (var i = 0; i < rows.length; i++) s.push(rows[i].cells[1].textContent); return s.join(","); }\
  b.click(); var up = spans(); b.click(); var down = spans();\
  var p = document.createElement("pre"); p.id = "result";\
  p.textContent = "all=" + all + " alert=" + alerts + " up=" + up + " down=" + down;\
  document.body.appendChild(p);\
})();\
</script></body>|' "$root/index.html" > "$root/.browser-test.html"
  cr --dump-dom "file://$root/.browser-test.html" > "$T/dom2" 2> "$T/dom2.err"
  rm -f "$root/.browser-test.html"
  res=$(sed -n 's|.*<pre id="result">\(.*\)</pre>.*|\1|p' "$T/dom2")
  # what the page should show, from its own table: the rows whose text has "alert", the span numbers
  n_all=$(grep -c '^<tr><td>' "$root/index.html")
  n_alert=$(grep '^<tr><td>' "$root/index.html" | sed 's/<[^>]*>//g' | grep -ci alert)
  up=$(grep '^<tr><td>' "$root/index.html" | sed 's|^<tr><td><a[^>]*>[^<]*</a></td><td data-v="\([0-9]*\)">.*|\1|' | sort -n | tr '\n' ',' | sed 's/,$//')
  down=$(echo "$up" | tr ',' '\n' | sort -rn | tr '\n' ',' | sed 's/,$//')
  check '[ "$res" = "all=$n_all alert=$n_alert up=$up down=$down" ]' \
    "browser: filter \"alert\" and sort by span ($res; expected all=$n_all alert=$n_alert up=$up down=$down)"
  # screenshots for a person to look at
  span=$(find "$root" -mindepth 3 -maxdepth 3 -name index.html -path '*/span-*' | sort | tail -1)
  period=$(find "$root" -mindepth 4 -maxdepth 4 -name index.html -path '*/span-*' | sort | tail -1)
  for w in 1280x900 390x844; do
    cr --window-size=$w --screenshot="$shots/line-index-$w.png" "file://$root/index.html" > /dev/null 2>&1
    cr --window-size=$w --screenshot="$shots/span-$w.png" "file://$span" > /dev/null 2>&1
    cr --window-size=$w --screenshot="$shots/span-period-$w.png" "file://$period" > /dev/null 2>&1
  done
  check '[ "$(ls "$shots"/*.png 2> /dev/null | wc -l)" -eq 6 ] && file "$shots"/*.png | grep -c "PNG image data" | grep -qx 6' \
    "browser: six screenshots in $shots"
}
