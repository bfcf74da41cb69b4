/* textbreak.c -- the dossier's line-break rule (textbreak.h). */
#include "textbreak.h"

/* Only the ASCII space and line ends separate words: a no-break space (U+00A0, "60 g" kept
 * together) is a multi-byte sequence and stays inside its word, as it should. */
static int is_gap(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

int cu_text_may_break(const char *text, size_t len, size_t i)
{
    if (i == 0)
        return 1;
    if (i >= len)
        return 0;
    return is_gap(text[i - 1]) && !is_gap(text[i]);
}

int cu_text_next_word(const char *text, size_t len, size_t *pos, size_t *start, size_t *end)
{
    size_t i = *pos;
    while (i < len && is_gap(text[i]))
        i++;
    if (i >= len) {
        *pos = len;
        return 0;
    }
    *start = i;
    while (i < len && !is_gap(text[i]))
        i++;
    *end = i;
    *pos = i;
    return 1;
}
