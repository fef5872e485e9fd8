#!/bin/sh
# The tests compare softgl with Mesa (OSMesa, llvmpipe) and with freeglut under Xvfb, and drive
# real windows there with xdotool.
# Install the Debian packages when they are missing and we are root; otherwise say what to install.
missing=""
ldconfig -p 2>/dev/null | grep -q 'libOSMesa\.so' || missing="$missing libosmesa6"
command -v Xvfb >/dev/null 2>&1 || missing="$missing xvfb"
ldconfig -p 2>/dev/null | grep -q 'libglut\.so' || missing="$missing freeglut3-dev"
command -v xdotool >/dev/null 2>&1 || missing="$missing xdotool"
# The viewer's window is Tk: Python's _tkinter needs Debian's Tk library.
${PYTHON:-python3} -c 'import tkinter' >/dev/null 2>&1 || missing="$missing libtk8.6"
# The bitmap-font data is regenerated from these X11 fonts in a test (tools/gen_bitmap_fonts.py).
[ -f /usr/share/fonts/X11/misc/8x13-ISO8859-1.pcf.gz ] || missing="$missing xfonts-base"
[ -f /usr/share/fonts/X11/75dpi/timR24-ISO8859-1.pcf.gz ] || missing="$missing xfonts-75dpi"
# The stroke-font data is regenerated from the Hershey fonts in a test (tools/gen_stroke_fonts.py).
[ -f /usr/share/hershey-fonts/rowmans.jhf ] || missing="$missing hershey-fonts-data"
# softgl run's toolkit tests run the same programs on real pygame / glfw / pyglet / Qt with
# Mesa's GLX under Xvfb; Qt's xcb platform plugin needs these libraries.
for pkg in libgl1-mesa-dri libglx-mesa0 libxcb-icccm4 libxcb-keysyms1 libxcb-xinerama0 libxcb-image0 \
           libxcb-render-util0 libxcb-xkb1 libxkbcommon-x11-0 libxcb-randr0 libxcb-shape0 libxcb-xfixes0; do
    dpkg -s "$pkg" >/dev/null 2>&1 || missing="$missing $pkg"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then
    echo "installing Debian packages:$missing"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q >/dev/null && apt-get install -y -q $missing >/dev/null || {
        echo "apt-get install$missing failed" >&2; exit 1; }
else
    echo "softgl's tests need these Debian packages:$missing" >&2
    echo "install them with: sudo apt-get install -y$missing" >&2
    exit 1
fi
