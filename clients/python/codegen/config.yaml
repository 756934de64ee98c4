project_name_override: sandgen-client
package_name_override: sandgen_client
post_hooks: []
