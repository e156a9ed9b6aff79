# scan_matcher parameters (private): the schema's defaults hold (doc/nodes.md has them
# all); put here only what differs. base_frame: defaults to <ns>/base_link.
