# bad-no-document: comments only, no YAML document, reported at 1:1.  # <-- error
# tests/cli/config_errors.sh checks the exit code 78, the position and these fragments:
# expect: no YAML document
# expect: expected a configuration with a 'bridge' section
