"""The live viewer of ``uniact serve``: a web page on the server's own port (docs/VIEWER.md).
Imports the core (streaming, plugin registry, the judge's trackers) and the standard library, never a plugin.

* :mod:`uniact_core.viewer.http` answers plain HTTP requests on the WebSocket port (websockets'
  ``process_request`` hook): the page, its bundled three.js + urdf-loader script, the G1 URDF and
  STL meshes (from the cached holosoma-retargeting wheel), with the server's token rules;
* :mod:`uniact_core.viewer.tracked` is the ``/track`` WebSocket endpoint: the server runs a tracker
  on the stream and sends the simulated robot's pose.

``static/`` is the built page and is committed; ``src/`` + ``package.json`` rebuild it (``make
viewer``, needs npm) — nothing is fetched at run time.
"""
