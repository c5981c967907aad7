"""SCL (IEC 61850-6): the typed model of SCL files and what the relays and the grid-state
publisher configure themselves from.

  loader.load / loads        file -> model (SclDocument)      writer.to_xml   model -> XML
  resolve.resolve_ied        one IED's publications and subscriptions as stream configs
  validate.validate_bytes    schema and semantic findings     extract.extract  SCD -> CID
  generate.generate          configs/microgrid.yaml -> the microgrid SCD model
  compose.compose_text       SCD -> docker-compose.yml        naming.DataSetNames  values by name
"""

from ied._exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "errors": ("ConfigError", "SclError"),
    "model": ("SclDocument",),
    "loader": ("load", "loads"),
    "writer": ("to_xml", "write"),
    "resolve": ("GoosePublication", "IedConfiguration", "Subscription", "SvPublication",
                "resolve_all", "resolve_ied"),
    "validate": ("Finding", "Report", "validate_bytes"),
    "compose": ("compose_text",),
    "naming": ("DataSetNames",),
    "topology": ("Topology",),
})
