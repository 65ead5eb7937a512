// The memory budget of the device the page runs on (issue 12), in MB, for the app's covers
// (core/scene/memory_budget.h: a cover whose estimated peak is above it is refused before it
// is built, with what fits). `?memory=MB` in the link sets it (16 .. 2048). Else phones and
// tablets get far less than the app's 2 GB cap: iOS (an iPhone, an iPad, or an iPad that calls
// itself a Mac) 500 MB, since Safari kills tabs near 600 MB; Android 256 MB, since Chrome's wasm
// memory growth fails around 250-300 MB there. Elsewhere a quarter of navigator.deviceMemory
// where the browser gives it (Chrome; it says at most 8 GB), up to the app's own 1536 MB
// (kSceneCoverMemoryLimitMB). Returns {mb, from: 'link' | 'iOS' | 'Android' | 'deviceMemory' | 'default'}.
export function memoryBudget(params, nav = globalThis.navigator ?? {}) {
  const asked = Number(params.get('memory'));
  if (params.has('memory') && Number.isFinite(asked) && asked >= 16) return { mb: Math.min(asked, 2048), from: 'link' };
  const ua = nav.userAgent ?? '';
  if (/iPhone|iPad|iPod/.test(ua) || (/Macintosh/.test(ua) && nav.maxTouchPoints > 1)) return { mb: 500, from: 'iOS' };
  if (/Android/.test(ua)) return { mb: 256, from: 'Android' };
  if (nav.deviceMemory > 0) return { mb: Math.min(1536, (nav.deviceMemory * 1024) / 4), from: 'deviceMemory' };
  return { mb: 1536, from: 'default' };
}
