# Bash completion for walkctl: commands, topics (walkctl topics), and node names, parameters and the
# fields of a topic's messages from the live graph (walkctl list, walkctl params NODE, walkctl echo
# TOPIC --once; these wait for discovery, about a second).
# Use: source config/bash/walkctl-completion.bash   (scripts/build installs it to
# install/share/bash-completion/completions/walkctl).
_walkctl_nodes() { walkctl list 2>/dev/null | awk 'NR > 1 && NF > 1 && $1 != "PROCESS" { print $1 }' | sort -u; }
_walkctl_topics() { walkctl topics 2>/dev/null | awk '{ print $1 }'; }
_walkctl_params() { walkctl params "$1" 2>/dev/null | awk 'NR > 1 { print $1 }'; }
_walkctl_fields() { timeout 5 walkctl echo "$1" --once 2>/dev/null | awk -F': ' '$1 != "---" { print $1 }'; }

_walkctl() {
  local cur=${COMP_WORDS[COMP_CWORD]} command=${COMP_WORDS[1]:-} words=""
  if [ "$COMP_CWORD" -eq 1 ]; then
    words="list topics topic enable disable get set params param start stop echo hz walk --help --version"
  else
    case "$command" in
      enable | disable | get | params | start | stop) [ "$COMP_CWORD" -eq 2 ] && words=$(_walkctl_nodes) ;;
      set)
        if [ "$COMP_CWORD" -eq 2 ]; then words=$(_walkctl_nodes)
        elif [ "$COMP_CWORD" -eq 3 ]; then words=$(_walkctl_params "${COMP_WORDS[2]}"); fi ;;
      param)
        if [ "$COMP_CWORD" -eq 2 ]; then words="dump"
        elif [ "$COMP_CWORD" -eq 3 ]; then words=$(_walkctl_nodes); fi ;;
      topic)
        if [ "$COMP_CWORD" -eq 2 ]; then words="list info"
        elif [ "$COMP_CWORD" -eq 3 ] && [ "${COMP_WORDS[2]}" = info ]; then words=$(_walkctl_topics); fi ;;
      echo)
        if [ "$COMP_CWORD" -eq 2 ]; then words=$(_walkctl_topics)
        elif [ "${COMP_WORDS[COMP_CWORD - 1]}" = --field ]; then words=$(_walkctl_fields "${COMP_WORDS[2]}")
        else words="--count --once --field"; fi ;;
      hz) if [ "$COMP_CWORD" -eq 2 ]; then words=$(_walkctl_topics); else words="--window"; fi ;;
      walk) [ "$COMP_CWORD" -eq 2 ] && words="start stop step-length" ;;
    esac
  fi
  mapfile -t COMPREPLY < <(compgen -W "$words" -- "$cur")
}
complete -F _walkctl walkctl
