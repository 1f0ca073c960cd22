# The consumer programs from a plain Makefile, through pkg-config:
#   make -C examples/consumer OUT=/tmp/consumer
# with PKG_CONFIG_PATH=<prefix>/lib/pkgconfig unless libmalt-dev is installed.
OUT ?= .
PKG_CONFIG ?= pkg-config
ifneq ($(shell $(PKG_CONFIG) --atleast-version=0.2 malt && echo found),found)
$(error pkg-config finds no malt >= 0.2: install libmalt-dev, or set PKG_CONFIG_PATH=<prefix>/lib/pkgconfig)
endif
MALT_CFLAGS := $(shell $(PKG_CONFIG) --cflags malt)
MALT_LIBS := $(shell $(PKG_CONFIG) --libs malt)
CFLAGS ?= -O2 -Wall -Wextra
CXXFLAGS ?= -O2 -Wall -Wextra

all: $(OUT)/consumer_c $(OUT)/consumer_cpp

$(OUT)/consumer_c: consumer.c
	$(CC) $(CFLAGS) $(MALT_CFLAGS) -o $@ $< $(MALT_LIBS)

$(OUT)/consumer_cpp: consumer.cpp
	$(CXX) -std=c++17 $(CXXFLAGS) $(MALT_CFLAGS) -o $@ $< $(MALT_LIBS)

.PHONY: all
