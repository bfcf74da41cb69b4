/* version.h -- the program version, reported by --version and written into every result. */
#ifndef CU_VERSION_H
#define CU_VERSION_H
#define CU_VERSION "0.1.0"
#endif
