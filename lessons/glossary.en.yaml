# The glossary: term id -> title and Markdown text. Lessons and the facts panel link to the ids.
sheet:
  title: Sheet (layer)
  text: One of the $N$ copies of the surface that make up an $N$-fold cover. Away from the singularities, the cover looks like $N$ sheets lying over the surface.
fiber:
  title: Fiber
  text: All the points of the cover that lie over one point of the surface. Over a regular point it has $N$ points, one on each sheet; over a singularity of index $k/N$ it has $\gcd(k, N)$.
index:
  title: Index k/N
  text: How many turns the field's directions make as you walk once around a point, counted in steps of $1/N$ of a turn. A point of index $0$ is regular; any other is a singularity.
singularity:
  title: Singularity
  text: A point where the field has no well-defined directions, recognised by a non-zero index $k/N$.
ramification-point:
  title: Ramification point
  text: A point of the cover over a singularity where several sheets meet. Over a singularity of index $k/N$ there are $\gcd(k, N)$ of them, each joining $e = N/\gcd(k, N)$ sheets.
lifted-index:
  title: Lifted index
  text: The index of the ordinary vector field on the cover at a ramification point. For a singularity of index $I = k/N$ it is $(k - N)/\gcd(k, N) + 1$, which is $N I - (N - 1)$ when $k = \pm 1$.
cone-angle:
  title: Cone angle
  text: The total angle around a point, added up from the corners of the triangles that meet there. Around a ramification point joining $e$ sheets it is $e$ times the angle around the point below it.
chi:
  title: Euler characteristic χ
  text: $\chi = V - E + F$ for a triangulated surface. A sphere has $\chi = 2$, a torus $0$, a surface with $g$ handles $2 - 2g$.
genus:
  title: Genus
  text: The number of handles of a connected closed surface; $g = (2 - \chi)/2$.
component:
  title: Piece (component)
  text: A cover can fall into several separate pieces; it is connected when it is one piece.
construction:
  title: Construction step
  text: The stages of building a cover - seed face, region growing, cut graph, essential cut graph, cutting open, making $N$ layers, stitching - which the app can replay one at a time.
cut-graph:
  title: Cut graph
  text: The edges left over when faces are joined into one disk by region growing from a seed face. Cutting the surface along them gives a disk.
essential-cut-graph:
  title: Essential cut graph
  text: The edges of the cut graph across which the chosen directions do not match (a non-zero gap). Only these must be cut and re-glued with a shift between layers.
holonomy:
  title: Holonomy
  text: How much the field's directions turn when carried once around a loop that goes around a handle, in steps of $2\pi/N$.
riemann-hurwitz:
  title: Riemann-Hurwitz formula
  text: $\chi(\text{cover}) = N\,\chi(\text{surface}) - \sum_v (N - \gcd(k_v, N))$, the sum over the singularities. With first-order singularities ($k = \pm 1$) it reads $\chi = N\chi(S) - S(N-1)$ for $S$ singularities.
poincare-hopf:
  title: Poincaré-Hopf theorem
  text: The indices of a field's singularities add up to the Euler characteristic of the surface; for an $N$-RoSy, $\sum k = N\chi$.
rosy:
  title: N-RoSy field
  text: At every point, $N$ directions evenly spread around the circle ($N = 2$ a line field, $N = 4$ a cross field).
branched-cover:
  title: Branched cover
  text: A surface with a map onto another that is $N$-to-one except at finitely many branch points, where sheets meet.
docking-station:
  title: Docking station and tube
  text: A way to draw a cover so that you can see where its sheets join. Small disks around groups of singularities are cut out of every sheet; what lies over such a disk is a docking station, one piece joined to each sheet by a tube. The surface is the same cover, only placed differently in space.
self-intersection:
  title: Self-intersection
  text: A place where a drawing of a surface passes through itself. The surface itself never does; only where its points are put in space. The app counts the pairs of triangles that cross.
inflation:
  title: Inflation
  text: An animation that moves a small part of the cover, the disk around a ramification point or a band around a handle, onto a round shape (a hemisphere, half a torus), so that you can see that it is a disk or a handle. Only positions change; the surface stays the same.
