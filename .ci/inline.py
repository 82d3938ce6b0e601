#!/usr/bin/env python3
"""Makes dist/finger-ik.html: the whole page in one file that works opened from disk (file://), offline.

The stylesheet goes into a <style>, the favicon into a data: URL, the wasm (base64) into a
non-executable <script type="application/octet-stream"> data block, and the wasm-bindgen glue
plus main.js into one inline module script that starts the wasm from those bytes. No URL is
fetched at run time, so a Content-Security-Policy with the SHA-256 hashes of the two inline
elements (and no scheme or host source at all) allows exactly this page and nothing else.
Usage: python3 .ci/inline.py DIST_DIR
"""
import base64
import gzip
import hashlib
import re
import sys
from pathlib import Path

dist = Path(sys.argv[1] if len(sys.argv) > 1 else "dist")


def read(name):
    return (dist / name).read_text(encoding="utf-8")


def replace_once(text, old, new, what):
    """Replaces exactly one occurrence, or stops the build: a silent miss would ship a broken page."""
    if text.count(old) != 1:
        sys.exit(f"inline: expected one {what} ({old!r}), found {text.count(old)}")
    return text.replace(old, new)


def sha256(text):
    return "'sha256-" + base64.b64encode(hashlib.sha256(text.encode("utf-8")).digest()).decode() + "'"


def inline_safe(text, what):
    """Inline <script>/<style> content may not contain its own end tag (or an HTML comment opener)."""
    if re.search(r"</(script|style)|<!--", text, re.IGNORECASE):
        sys.exit(f"inline: {what} contains an end tag or '<!--' and cannot be inlined as is")
    return text


glue = read("pkg/finger_ik.js")
default = re.search(r"^export \{[^}]*\b(\w+) as default\b[^}]*\};?$", glue, re.MULTILINE)
if not default:
    sys.exit("inline: the wasm-bindgen glue has no default-exported init function")
main = read("main.js")
# main.js imports the glue's init; here the glue is in the same module, and init gets the wasm bytes.
main = replace_once(
    main,
    "import init from './pkg/finger_ik.js';",
    "const wasmText = document.getElementById('finger-ik-wasm').textContent.trim();\n"
    "const wasmBytes = Uint8Array.fromBase64 ? Uint8Array.fromBase64(wasmText)\n"
    "  : Uint8Array.from(atob(wasmText), (c) => c.charCodeAt(0));\n"
    f"const init = () => {default.group(1)}({{ module_or_path: wasmBytes }});",
    "glue import in main.js",
)
script = inline_safe("\n" + glue + "\n" + main, "the glue or main.js")
style = inline_safe("\n" + read("style.css"), "style.css")
wasm = base64.b64encode((dist / "pkg/finger_ik_bg.wasm").read_bytes()).decode()
icon = base64.b64encode((dist / "favicon.svg").read_bytes()).decode()

# script-src: only the hashed module and compiling the wasm from bytes; style-src: only the hashed
# <style>; img-src: the data: favicon and data:/blob: images the page makes (e.g. a canvas export).
csp = (
    f"default-src 'none'; script-src {sha256(script)} 'wasm-unsafe-eval'; style-src {sha256(style)}; "
    "img-src data: blob:; base-uri 'none'; form-action 'none'"
)
page = read("index.html")
page = re.sub(r'<meta http-equiv="Content-Security-Policy" content="[^"]*">',
              lambda _: f'<meta http-equiv="Content-Security-Policy" content="{csp}">', page, count=1)
if csp not in page:
    sys.exit("inline: index.html has no Content-Security-Policy meta to replace")
page = replace_once(page, '<link rel="icon" href="./favicon.svg" type="image/svg+xml">',
                    f'<link rel="icon" href="data:image/svg+xml;base64,{icon}" type="image/svg+xml">', "favicon link")
page = replace_once(page, '<link rel="stylesheet" href="./style.css">', f"<style>{style}</style>", "stylesheet link")
page = replace_once(page, '<script type="module" src="./main.js"></script>',
                    f'<script type="application/octet-stream" id="finger-ik-wasm">{wasm}</script>\n'
                    f'  <script type="module">{script}</script>', "main.js script")
out = dist / "finger-ik.html"
out.write_text(page, encoding="utf-8")
served = sum(p.stat().st_size for p in dist.rglob("*") if p.is_file() and p != out)
print(f"build: single file {out}: {out.stat().st_size} bytes, {len(gzip.compress(out.read_bytes(), 9))} gzipped; "
      f"the served files in {dist}/: {served} bytes", file=sys.stderr)
