//! Report claims checked against exact values: "the report says … / computed here …".
