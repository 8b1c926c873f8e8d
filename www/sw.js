// The service worker: the whole site, one build of it, for use offline after one visit.
// `make site` (scripts/site-build.mjs) replaces the BUILD line below with the build's id and its
// files with their SHA-256, so every build is a new worker script and the browser installs it.
// Install fetches every file from the network (`cache: "reload"`, past the HTTP cache), checks it
// against its hash and fills the build's own cache; one missing or changed file fails the install,
// so a cache never holds files of two builds. Requests are answered cache-first from that cache
// only. Activation deletes the caches of this scope's other builds. A new build waits until the page
// asks it to take over (its "Reload" notice, www/offline/offline.js) or every tab of the old one is closed.
// Relative URLs only: the scope is the folder the site is served from, whatever the host.
const BUILD = { build_id: "unbuilt", files: [] };

const CACHE_PREFIX = `footbridge-crowd ${self.registration.scope} `;
const CACHE = CACHE_PREFIX + BUILD.build_id;

const hex = (buffer) => [...new Uint8Array(buffer)].map((b) => b.toString(16).padStart(2, "0")).join("");

/** One file of the build from the network, checked against its hash; throws when it differs. */
async function fetchChecked({ path, sha256 }) {
  const response = await fetch(new Request(path, { cache: "reload" }));
  if (!response.ok) throw new Error(`${path}: HTTP ${response.status}`);
  const digest = hex(await crypto.subtle.digest("SHA-256", await response.clone().arrayBuffer()));
  if (digest !== sha256) throw new Error(`${path}: not the file of build ${BUILD.build_id}`);
  return response;
}

async function precache() {
  const cache = await caches.open(CACHE);
  const responses = await Promise.all(BUILD.files.map(fetchChecked));
  // the site's folder URL is its index page
  const index = BUILD.files.findIndex(({ path }) => path === "index.html");
  if (index >= 0) await cache.put("./", responses[index].clone());
  await Promise.all(BUILD.files.map(({ path }, i) => cache.put(path, responses[i])));
  await cache.put("build.json", new Response(JSON.stringify(BUILD), { headers: { "Content-Type": "application/json" } }));
}

self.addEventListener("install", (event) => {
  if (BUILD.files.length) event.waitUntil(precache());
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    (async () => {
      for (const name of await caches.keys()) if (name.startsWith(CACHE_PREFIX) && name !== CACHE) await caches.delete(name);
      await self.clients.claim();
    })(),
  );
});

self.addEventListener("message", (event) => {
  if (event.data === "take-over") self.skipWaiting();
});

self.addEventListener("fetch", (event) => {
  const { request } = event;
  if (request.method !== "GET" || new URL(request.url).origin !== self.location.origin) return;
  event.respondWith(
    (async () => {
      // the site's state is in the query (the calculator's URL), never part of a file's name
      const cached = await (await caches.open(CACHE)).match(request, { ignoreSearch: true });
      return cached ?? fetch(request);
    })(),
  );
});
