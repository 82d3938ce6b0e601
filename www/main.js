// Loads the wasm module; its start function mounts the Leptos app into <body>.
import init from './pkg/finger_ik.js';

init().catch((error) => {
  const banner = document.createElement('p');
  banner.className = 'load-error';
  banner.textContent = `Finger IK could not start: ${error}`;
  document.body.append(banner);
});
