// Offline after one visit: registers the service worker (sw.js, scope: the site's folder), shows
// the build the page was served from (build.json, through the worker's cache once it controls the
// page), and when a newer build has installed, says so with a Reload button that lets it take over.
// Once a newer worker takes control the page reloads, so it never runs files of two builds.
// For the e2e: document.body.dataset.build (the build id) and dataset.update ("ready" when a newer
// build waits).

const $ = (id) => document.getElementById(id);

/** The build id of the files this page came from, into the footer and `data-build`. */
async function showBuild() {
  try {
    const response = await fetch("build.json");
    if (!response.ok) return; // www/ served unbuilt: no build id
    const { build_id: id } = await response.json();
    $("build-id").textContent = `build ${id}`;
    document.body.dataset.build = id;
  } catch {
    // no build id to show (not built, or offline before the first visit completed)
  }
}

/** Shows the Reload notice for the waiting worker `waiting`. */
function offerUpdate(waiting) {
  const notice = $("update-notice");
  notice.hidden = false;
  document.body.dataset.update = "ready";
  $("update-reload").onclick = () => waiting.postMessage("take-over");
}

/** Watches `registration` for a newer build that has finished installing. */
function watchForUpdates(registration) {
  if (registration.waiting && navigator.serviceWorker.controller) offerUpdate(registration.waiting);
  registration.addEventListener("updatefound", () => {
    const installing = registration.installing;
    installing?.addEventListener("statechange", () => {
      if (installing.state === "installed" && navigator.serviceWorker.controller) offerUpdate(installing);
    });
  });
}

export function startOffline() {
  showBuild();
  if (!("serviceWorker" in navigator)) return;
  const controlled = Boolean(navigator.serviceWorker.controller);
  navigator.serviceWorker.addEventListener("controllerchange", () => {
    // a newer build took over (here or in another tab) and deleted this one's cache
    if (controlled) location.reload();
  });
  navigator.serviceWorker
    .register("sw.js")
    .then(watchForUpdates)
    .catch(() => {
      // offline with no worker yet, or a host without service workers: the page works online
    });
}
