/* textbreak.h -- where a line of dossier text may break (issue 15).
 *
 * An inspector reads identifiers -- scene ids such as "150kg-16m-edge-sphere", check ids such
 * as "ground_contact.min_clearance", file names such as "cushion-large.yaml" -- and a line break
 * inside one ("min_clearan-ce", "150kg-16m-|edge") makes a different-looking name.  Unicode line
 * breaking (UAX #14, what pango applies) breaks after '-' and '/' and, with character wrapping,
 * anywhere.  The dossier's rule is narrower: a line breaks only at a space (or an explicit line
 * end); every run of other characters is one word that is never split.  A word that does not
 * fit its width is set in a smaller font instead (chart.c's table cells), or overflows into the
 * margin of a full-width paragraph, which no word of the dossier comes near.
 *
 * Pure functions on UTF-8 bytes, no pango: the drawing code applies them to its layouts
 * (cu_layout_keep_words in chart.h), the tests check them directly.
 */
#ifndef CU_TEXTBREAK_H
#define CU_TEXTBREAK_H

#include <stddef.h>

/* 1 when a line of text[0..len) may begin at byte offset i: i is 0, or the byte before it is a
 * space or a line end and text[i] is not one.  0 everywhere else, inside a word in particular. */
int cu_text_may_break(const char *text, size_t len, size_t i);

/* The next word of text[0..len) at or after *pos: [*start, *end) in bytes, a maximal run of
 * bytes that are neither spaces nor line ends; *pos moves past it.  0 when there is none. */
int cu_text_next_word(const char *text, size_t len, size_t *pos, size_t *start, size_t *end);

#endif
