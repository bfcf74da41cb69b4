# cushion.bash -- bash completion for cushion(1): verbs, each verb's options and its files.
# Installed as $(PREFIX)/share/bash-completion/completions/cushion; or: source completion/cushion.bash
#
# The verbs and options are read from the program itself (`cushion --help`, `cushion help VERB`),
# so the completion cannot drift from the program.  An option followed by an argument in its usage
# (`--out DIR`, `--unit g|m/s^2|N|kN`) takes a value; the value is completed by what it names:
# YAML files for --table, --cushion, --case, --standard and --template, JSON for --with, directories for
# DIR, files for FILE, and the literal choices of the usage (`g`, `kN`, `now`, `-`).

_cushion_verbs()
{
    "$1" --help 2>/dev/null | sed -n '/^verbs:/,/^$/s/^  \([a-z][a-z0-9-]*\) .*/\1/p'
}

# the options of a verb, one per line; "--opt ARG" for one that takes a value
_cushion_options()
{
    "$1" help "$2" 2>/dev/null | sed -n '/^usage:/,/^$/p' |
        grep -o -- '--[a-z][a-z0-9-]*\( [^][()| -][^][() ]*\)\?' | sort -u
}

# files ending in one of the given extensions, and directories to descend into
_cushion_files()
{
    local cur=$1 ext
    shift
    COMPREPLY=()
    for ext in "$@"; do
        COMPREPLY+=($(compgen -f -X "!*.$ext" -- "$cur"))
    done
    COMPREPLY+=($(compgen -d -- "$cur"))
}

_cushion()
{
    local prog=${COMP_WORDS[0]} cur=${COMP_WORDS[COMP_CWORD]} prev= verb=${COMP_WORDS[1]}
    [ "$COMP_CWORD" -gt 0 ] && prev=${COMP_WORDS[COMP_CWORD-1]}
    COMPREPLY=()
    compopt -o filenames 2>/dev/null
    if [ "$COMP_CWORD" -eq 1 ]; then
        COMPREPLY=($(compgen -W "$(_cushion_verbs "$prog") help --help --version" -- "$cur"))
        return 0
    fi
    if [ "$verb" = help ]; then
        [ "$COMP_CWORD" -eq 2 ] && COMPREPLY=($(compgen -W "$(_cushion_verbs "$prog")" -- "$cur"))
        return 0
    fi
    local opts line takes=
    opts=$(_cushion_options "$prog" "$verb")
    [ -n "$opts" ] || return 0
    # the previous word an option that takes a value: complete the value
    while read -r line; do
        [ "${line%% *}" = "$prev" ] && [ "$line" != "$prev" ] && takes=${line#* }
    done <<< "$opts"
    if [ -n "$takes" ]; then
        case "$prev" in
        --table|--cushion|--case|--standard|--template) _cushion_files "$cur" yaml yml ;;
        --with) _cushion_files "$cur" json ;;
        *)
            local alt words=
            for alt in ${takes//|/ }; do
                case "$alt" in
                DIR) COMPREPLY+=($(compgen -d -- "$cur")) ;;
                FILE) COMPREPLY+=($(compgen -f -- "$cur")) ;;
                # a placeholder (NAME, LIST; N alone), but the unit N among choices is a word
                [[:upper:]]) [ "$alt" != "$takes" ] && words+=" $alt" ;;
                [[:upper:]][[:upper:]]*) ;;
                *) words+=" $alt" ;;
                esac
            done
            [ -n "$words" ] && COMPREPLY+=($(compgen -W "$words" -- "$cur")) ;;
        esac
        return 0
    fi
    if [[ "$cur" == -* ]]; then
        COMPREPLY=($(compgen -W "$(sed 's/ .*//' <<< "$opts") --help" -- "$cur"))
        return 0
    fi
    case "$verb" in
    metrics) _cushion_files "$cur" csv ;;
    report) _cushion_files "$cur" json ;;
    lookup) ;;
    *) _cushion_files "$cur" yaml yml ;;
    esac
    return 0
}

complete -F _cushion cushion
