// src/components/StereoFlight.jsx: a <stereo-flight> element for MDX pages. Copy the
// stereoflight package folder to static/stereoflight/ (Docusaurus serves static/ at the site's
// root); the module is loaded in the browser only, once, when the first instance appears.
import React, { useEffect } from 'react';
import useBaseUrl from '@docusaurus/useBaseUrl';

export default function StereoFlight({ style, children, ...options }) {
  const src = useBaseUrl('/stereoflight/stereoflight.js');
  useEffect(() => {
    // Not bundled: the browser loads the package's own module (and its WebAssembly beside it).
    import(/* webpackIgnore: true */ src);
  }, [src]);
  // The options are the element's attributes: maneuver, view, ui, lesson, goals (JSON text)…
  const attributes = Object.fromEntries(Object.entries(options).map(([k, v]) =>
    [k, typeof v === 'object' ? JSON.stringify(v) : String(v)]));
  return (
    <stereo-flight {...attributes} style={{ display: 'block', height: 360, ...style }}>
      {children ?? 'Loading stereoflight…'}
    </stereo-flight>
  );
}
