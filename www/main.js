// Loads the wasm module; its start function mounts the Leptos app into <body>.
import init from './pkg/finger_ik.js';

init().catch((error) => {
  const banner = document.createElement('p');
  banner.className = 'load-error';
  banner.textContent = `Finger IK could not start: ${error}`;
  document.body.append(banner);
});

// A panic inside the wasm module stops it for good. Its panic hook sends this event with the
// message; the banner is plain JavaScript, so its buttons work although the module has stopped.
window.addEventListener('finger-ik-panic', (event) => {
  if (document.querySelector('[data-testid="panic-banner"]')) return;
  const banner = document.createElement('div');
  banner.className = 'panic-banner';
  banner.setAttribute('role', 'alert');
  banner.dataset.testid = 'panic-banner';
  const title = document.createElement('p');
  title.className = 'panic-title';
  title.textContent = 'Finger IK stopped because of an internal error. Your last scene is kept: reload to continue from it, or reset to the report\'s scene.';
  const detail = document.createElement('p');
  detail.className = 'panic-detail';
  detail.textContent = String(event.detail ?? 'unknown error');
  const reload = document.createElement('button');
  reload.textContent = 'reload';
  reload.dataset.testid = 'panic-reload';
  reload.addEventListener('click', () => location.reload());
  const reset = document.createElement('button');
  reset.textContent = 'reset scene';
  reset.dataset.testid = 'panic-reset';
  reset.addEventListener('click', () => {
    // Where the app keeps the last scene: it names the key on <body> when it starts.
    const key = document.body.dataset.sceneKey;
    try { if (key) localStorage.removeItem(key); } catch { /* storage may be off */ }
    location.replace(location.pathname);
  });
  banner.append(title, detail, reload, reset);
  document.body.prepend(banner);
  reset.focus();
});
