# bash completion for strainwatch(1)                       -*- shell-script -*-
# Installed as /usr/share/bash-completion/completions/strainwatch. Uses
# bash-completion's _filedir when it is loaded and plain compgen otherwise.
# The option lists follow 'strainwatch COMMAND --help' (tests/cli/man_help.sh checks).

_strainwatch_commands="demo modes simulate ingest calibrate assess report run index passages trains config"
_strainwatch_globals="-q --quiet -v --verbose --progress= -h --help --version"

# the options of command $1
_strainwatch_options() {
  case $1 in
    demo) echo "-o --output" ;;
    modes) echo "-c --config --json" ;;
    simulate)
      echo "-c --config -o --output --period --passages --seed --train --speed --load --damage" \
        "--noise --irregularity --drift --offset --truth --format --temperature --environment" \
        "--sensor-fault --jobs" ;;
    ingest) echo "-c --config -a --archive --jobs" ;;
    calibrate) echo "-c --config -a --archive --baseline --span --jobs" ;;
    assess) echo "-c --config -a --archive --period --baseline -o --output" ;;
    report)
      echo "-c --config -a --archive --period --baseline -o --output --span --dpi --render-threads" \
        "--template --lang --page-dpi --no-index" ;;
    run) echo "-c --config -a --archive --inbox -o --output -l --line --shard --jobs --summary --lang" ;;
    index) echo "-l --line -a --archive -o --output --lang" ;;
    passages) echo "-c --config -a --archive --period --span --json" ;;
    trains) echo "-a --archive --passage --name --span -o --output" ;;
    config) echo "-c --config" ;;
  esac
  echo "-h --help"
}

# COMPREPLY from file names (_strainwatch_files) or folder names (_strainwatch_dirs)
_strainwatch_files() {
  if declare -F _filedir > /dev/null; then
    _filedir
  else
    compopt -o filenames 2> /dev/null
    local IFS=$'\n'
    COMPREPLY=($(compgen -f -- "$1"))
  fi
}
_strainwatch_dirs() {
  if declare -F _filedir > /dev/null; then
    _filedir -d
  else
    compopt -o filenames 2> /dev/null
    local IFS=$'\n'
    COMPREPLY=($(compgen -d -- "$1"))
  fi
}

_strainwatch() {
  COMPREPLY=()
  local cur=${COMP_WORDS[COMP_CWORD]} prev= pre=
  [ "$COMP_CWORD" -gt 0 ] && prev=${COMP_WORDS[COMP_CWORD - 1]}
  # readline splits "--opt=value" at '=' (COMP_WORDBREAKS): complete the value of --opt
  if [ "$cur" = "=" ]; then
    cur=
  elif [ "$prev" = "=" ]; then
    prev=${COMP_WORDS[COMP_CWORD - 2]}
  elif [[ $cur == --*=* ]]; then
    prev=${cur%%=*} pre=${cur%%=*}= cur=${cur#*=}
  fi

  # the command: the first word after the global options
  local i w cmd= sub= line=
  for ((i = 1; i < COMP_CWORD; i++)); do
    w=${COMP_WORDS[i]}
    if [ -z "$cmd" ]; then
      case $w in
        = | -*) ;;
        *) [ "${COMP_WORDS[i - 1]}" = "=" ] || cmd=$w ;;
      esac
    else
      case $w in
        -l | --line) line=1 ;;
        show) [ "$cmd" = config ] && sub=show ;;
        learn) [ "$cmd" = trains ] && sub=learn ;;
      esac
    fi
  done

  local values=
  if [ -z "$cmd" ]; then
    case $prev in
      --progress) values="auto always never" ;;
    esac
    if [ -n "$values" ]; then
      COMPREPLY=($(compgen -P "$pre" -W "$values" -- "$cur"))
    elif [[ $cur == -* ]]; then
      COMPREPLY=($(compgen -W "$_strainwatch_globals" -- "$cur"))
      [[ ${COMPREPLY[*]} == *= ]] && compopt -o nospace 2> /dev/null
    else
      COMPREPLY=($(compgen -W "$_strainwatch_commands" -- "$cur"))
    fi
    return 0
  fi

  # the value of the option before the word
  case $prev in
    -c | --config | --template) _strainwatch_files "$cur"; return 0 ;;
    -l | --line) [ "$cmd" = run ] || [ "$cmd" = index ] && { _strainwatch_files "$cur"; return 0; } ;;
    -a | --archive)
      case $cmd in
        index) _strainwatch_dirs "$cur" ;;
        run) if [ -n "$line" ]; then _strainwatch_dirs "$cur"; else _strainwatch_files "$cur"; fi ;;
        *) _strainwatch_files "$cur" ;;
      esac
      return 0 ;;
    -o | --output)
      if [ "$cmd" = assess ] || [ "$cmd" = trains ]; then _strainwatch_files "$cur"; else _strainwatch_dirs "$cur"; fi
      return 0 ;;
    --inbox) _strainwatch_dirs "$cur"; return 0 ;;
    --load) values="empty partial normal full" ;;
    --format) values="csv hdf5" ;;
    --irregularity) values="tbt3352 german-low german-high none" ;;
    --environment) values="config none" ;;
    --lang) values="en zh-CN" ;;
    --train) values="CRH2 CRH380A HSLM-A1 HSLM-A2 HSLM-A3 HSLM-A4 HSLM-A5 HSLM-A6 HSLM-A7 HSLM-A8 HSLM-A9 HSLM-A10" ;;
    --period | --passages | --seed | --speed | --damage | --noise | --drift | --offset | --jobs | --temperature | \
      --baseline | --span | --dpi | --render-threads | --page-dpi | --shard | --passage | --name)
      return 0 ;; # a number, a period id or a SPEC: nothing to offer
  esac
  if [ -n "$values" ]; then
    COMPREPLY=($(compgen -P "$pre" -W "$values" -- "$cur"))
    return 0
  fi

  if [ "$cmd" = config ] && [ -z "$sub" ] && [[ $cur != -* ]]; then
    COMPREPLY=($(compgen -W "show" -- "$cur"))
  elif [ "$cmd" = trains ] && [ -z "$sub" ] && [[ $cur != -* ]]; then
    COMPREPLY=($(compgen -W "learn" -- "$cur"))
  elif [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$(_strainwatch_options "$cmd")" -- "$cur"))
  elif [ "$cmd" = ingest ]; then
    _strainwatch_files "$cur" # PATH...: record files and folders
  fi
  return 0
}
complete -F _strainwatch strainwatch
