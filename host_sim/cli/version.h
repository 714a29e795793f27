/* version.h - the one place the tool's version is set. `crashsim --version`
 * prints it with the core's number type; the Makefile puts it into the man
 * page (crashsim.1) it installs. */
#ifndef CRASHSIM_VERSION
#define CRASHSIM_VERSION "0.9.0"
#endif
