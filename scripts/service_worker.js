// The site's service worker (issue 12, offline use), written to public/sw.js by
// scripts/build_web.mjs, which puts VERSION (a hash of every file of the build) and FILES
// (every file of public/, as URLs relative to this script) above this text.
//
// It keeps one cache per build, `bcs-VERSION`, filled when it installs: after a first visit
// the app and the lessons work with no network (a student on a train). Requests go to the
// network first, so an online visit always gets the site as it is now; the cache answers
// only when the network cannot (no connection, the server gone). A new build changes this
// file (its VERSION), so the browser installs the new worker, which takes over at once and
// deletes the caches of older builds: an old build is never served once a new one was seen.
/* global VERSION, FILES */
const CACHE = `bcs-${VERSION}`;

self.addEventListener('install', (event) => {
  event.waitUntil(caches.open(CACHE).then((cache) => cache.addAll(FILES)).then(() => self.skipWaiting()));
});

self.addEventListener('activate', (event) => {
  event.waitUntil(caches.keys()
    .then((keys) => Promise.all(keys.filter((k) => k.startsWith('bcs-') && k !== CACHE).map((k) => caches.delete(k))))
    .then(() => self.clients.claim()));
});

// The cached copy of a request: a page's address with any query (?explore=1, ?scene=...) or
// hash is the page itself.
async function cached(request) {
  const cache = await caches.open(CACHE);
  return (await cache.match(request)) ?? (request.mode === 'navigate' ? cache.match(request, { ignoreSearch: true }) : undefined);
}

self.addEventListener('fetch', (event) => {
  const { request } = event;
  if (request.method !== 'GET' || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith(fetch(request).catch(async (e) => {
    const hit = await cached(request);
    if (hit) return hit;
    throw e;
  }));
});
