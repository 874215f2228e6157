/* foilcat FMI layer: the hulls that instances of one configuration share.
 *
 * A hull (the checked mesh, its hierarchy and its static equilibrium) is
 * read-only once built (hull.h), and every instance of a configuration
 * builds the same one: so instances in one process share it instead of
 * building it again (docs/benchmark.md: a first instance of the default
 * 4k-facet hull takes about 5 ms and 1.9 MB, a second well under a
 * millisecond and a few tens of kB; the hull of 64k facets takes about
 * 150 ms to build).
 *
 * This is the project's one piece of process-wide mutable state, and the
 * only one allowed: FMI 2.0 gives an FMU nothing that outlives an instance
 * but the process, so two instances can only find each other's hull
 * through it. It is kept to a table of (what the hull is built from, the
 * hull, how many instances hold it) under one mutex; the hulls in it never
 * change, and each is freed when its last instance lets it go, so nothing
 * survives the last instance and no instance can see another's state. A
 * file cache (a built hull written next to the mesh and mapped by later
 * instances) would avoid the table but not the global state: it is shared
 * too, outlives the process, and needs a writable place and checks on what
 * it reads. */
#ifndef FCF_HULLCACHE_H
#define FCF_HULLCACHE_H

#include <stddef.h>

#include "foilcat/foilcat.h"

/* The hull of cfg: the one another instance holds when it was built from
 * the same mesh (the file's bytes) and the same values (mass properties,
 * water density, gravity, length), else a new one. NULL with a message
 * naming the file on failure. Release it with fcf_HullRelease. `shared`
 * (if not NULL) tells whether it was another instance's. */
const fc_Hull *fcf_HullAcquire(const fc_Config *cfg, int *shared, char *err, size_t errSize);

/* One instance less holds it; the last one frees it. NULL is ignored. */
void fcf_HullRelease(const fc_Hull *hull);

#endif
