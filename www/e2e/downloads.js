// The files the page offers for download, caught in the page instead of saved: run
// `captureDownloads` in the page (it is self-contained), click an export, then await
// `window.__downloads` (a list of promises of { download, body }).

/** Records the files the page offers for download (it clicks an `<a download>`), instead of saving them. */
export function captureDownloads() {
  // The page's CSP allows no fetch of blob: or data: URLs: the Blob is kept as it is made.
  window.__downloads = [];
  const blobs = new Map();
  const make = URL.createObjectURL;
  URL.createObjectURL = (blob) => { const url = make(blob); blobs.set(url, blob); return url; };
  HTMLAnchorElement.prototype.click = function () {
    const { download, href } = this;
    const body = blobs.has(href) ? blobs.get(href).text() : Promise.resolve(href);
    window.__downloads.push(body.then((text) => ({ download, body: text })));
  };
}
