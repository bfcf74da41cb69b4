# Builds the example against an installed libcushion (make install): pkg-config finds it.
# With a DESTDIR or non-standard prefix: make PKG_CONFIG_PATH=$PREFIX/lib/pkgconfig
CC     ?= cc
CFLAGS ?= -std=c11 -Wall -Wextra -O2

cushion-example: cushion-example.c
	$(CC) $(CFLAGS) $< -o $@ $$(pkg-config --cflags --libs cushion)

clean:
	rm -f cushion-example
