# ralign::io — mesh file formats and the JSON curve document.
