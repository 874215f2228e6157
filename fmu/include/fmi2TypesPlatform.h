/* FMI 2.0 platform types (standard-conforming declarations for foilcat).
 *
 * Written from the FMI 2.0.x specification, section 2.1.2: the "default"
 * platform, with a double for reals and an int for integers and booleans. */
#ifndef fmi2TypesPlatform_h
#define fmi2TypesPlatform_h

#define fmi2TypesPlatform "default"

typedef void *fmi2Component;            /* an instance of the model */
typedef void *fmi2ComponentEnvironment; /* the importer's own pointer */
typedef void *fmi2FMUstate;             /* a saved copy of an instance */
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

#endif
